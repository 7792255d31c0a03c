#pragma once
// Locates the shipped data (data/orbits) through one setting: the TTLSIM_SHARED_DIR environment
// variable, which ctest sets from the CMake cache variable of the same name (default: the source
// tree). Under CI (CI=true) a missing folder is a failure, elsewhere the test is skipped.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace ttlsim::testing {

inline std::filesystem::path shared_dir() {
  const char* env = std::getenv("TTLSIM_SHARED_DIR");
  return env ? std::filesystem::path(env) : std::filesystem::path(".");
}

inline bool under_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// The root of the source tree (for golden files under tests/golden).
inline std::filesystem::path source_dir() {
  const char* env = std::getenv("TTLSIM_SOURCE_DIR");
  return env ? std::filesystem::path(env) : std::filesystem::path(".");
}

// The shipped parameter file, params/lisa.toml.
inline std::filesystem::path shipped_params() { return source_dir() / "params/lisa.toml"; }

}  // namespace ttlsim::testing

// Use at the top of a test: yields `path` (under the data root) or skips/fails when it is missing.
#define TTLSIM_REQUIRE_SHARED(var, relative)                                              \
  const std::filesystem::path var = ::ttlsim::testing::shared_dir() / (relative);         \
  if (!std::filesystem::exists(var)) {                                                    \
    if (::ttlsim::testing::under_ci()) FAIL() << "shared data missing under CI: " << var; \
    GTEST_SKIP() << "shared data not found: " << var << " (set TTLSIM_SHARED_DIR)";       \
  }
