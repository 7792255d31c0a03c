#pragma once
// Error types. Every user-facing failure names what is wrong (file, key, allowed range); the
// exit code tells scripts how the program ended (documented in docs/campaign-spec.md).
#include <stdexcept>
#include <string>

namespace ttlsim {

enum class ExitCode : int {
  ok = 0,
  failure = 1,       // an internal or numerical failure
  bad_input = 2,     // a config, file or argument is invalid
  incomplete = 3,    // a campaign stopped with work left (drained, or retryable failures); --resume
  tasks_failed = 4,  // a campaign finished with deterministic task failures; a rerun gives the same
};

// Base of all ttlsim errors.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  virtual ExitCode exit_code() const { return ExitCode::failure; }
};

// Bad input from the user: files, datasets, config keys, values out of range.
class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(what) {}
  ExitCode exit_code() const override { return ExitCode::bad_input; }
};

// A computation went wrong (NaN/Inf state, singular system, divergence).
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& what) : Error(what) {}
};

// The environment failed, not the input: a write, the memory, a file system. Retrying may succeed.
class EnvironmentError : public Error {
 public:
  explicit EnvironmentError(const std::string& what) : Error(what) {}
};

}  // namespace ttlsim
