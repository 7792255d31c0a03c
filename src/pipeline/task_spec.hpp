#pragma once
// What one task is given: the contract between the campaign runner and the pipeline
// (docs/architecture.md, "One task"). The campaign resolves a scenario (a tree of
// config keys, stored flat by dotted path), splits it into the simulation part and the analysis
// part using the axis each key declares, and derives the keys that seed the random streams.
//
//   simulate(SimSpec)                 — depends on simulation keys, campaign seed and seed index only;
//   analyse(simulation, AnalysisSpec) — evaluates one analysis variant on an existing simulation.
#include <array>
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/error.hpp"

namespace ttlsim::pipeline {

// A scenario value. TOML integers are stored as numbers (double): every scenario number is a
// physical quantity in SI units, and one type keeps `86400` and `86400.0` the same scenario.
using Value = std::variant<bool, double, std::string, std::vector<double>, std::vector<std::string>>;

// A scenario: dotted path ("ttl.level") → value. std::map keeps the paths sorted, which the
// canonical serialisation relies on.
using Scenario = std::map<std::string, Value>;

enum class Axis { simulation, analysis };
// What a key's value means for a task's identity (docs/campaign-spec.md, "Keys"):
//   physical — enters every key; numerics — a numerical method's choice (integrator, node spacing):
//   enters the task key but not the noise key, so a seed draws the same noise whichever method runs
//   it; location — where an input file is: enters no key (the file's content does, see ResolvedInputs).
enum class Role { physical, numerics, location };
enum class Kind { boolean, number, string, number_list, string_list };

// One config key a pipeline accepts. The campaign rejects keys that no KeySpec declares and
// values outside [min, max] or outside choices (for strings and string lists).
struct KeySpec {
  std::string path;  // dotted path, e.g. "maneuver.amplitude"
  Kind kind = Kind::number;
  Axis axis = Axis::simulation;
  std::string units;  // SI units of a number ("" for dimensionless or non-numeric keys)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices;  // allowed strings (empty: any)
  std::string doc;                   // one line for `ttlsim campaign keys` and the docs
  Value default_value;               // used when neither base nor grid sets the key
  Role role = Role::physical;
  bool truth = false;  // an analysis key the true coefficients depend on (enters the truth key)
};

// A 256-bit key (SHA-256 digest). word(0), word(1) (little-endian 64-bit words of the first 16
// bytes) are what a Philox4x64 generator takes as its key.
struct Key {
  std::array<std::uint8_t, 32> bytes{};
  std::uint64_t word(int i) const {
    std::uint64_t w = 0;
    for (int b = 7; b >= 0; --b) w = (w << 8) | bytes[static_cast<std::size_t>(8 * i + b)];
    return w;
  }
  std::string hex() const {
    static constexpr char digits[] = "0123456789abcdef";
    std::string s;
    for (auto b : bytes) {
      s += digits[b >> 4];
      s += digits[b & 15];
    }
    return s;
  }
  friend bool operator==(const Key&, const Key&) = default;
};

// Cooperative time budget: long computations call check() between stages; an expired budget
// ends the task as failed (the campaign records the message and goes on).
class BudgetExceeded : public Error {
 public:
  explicit BudgetExceeded(const std::string& what) : Error(what) {}
};

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline() = default;  // unlimited
  explicit Deadline(double seconds)
      : limited_(seconds > 0),
        end_(Clock::now() +
             std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))),
        seconds_(seconds) {}
  bool expired() const { return limited_ && Clock::now() >= end_; }
  void check(std::string_view stage) const {
    if (expired())
      throw BudgetExceeded("time budget of " + std::to_string(seconds_) + " s exceeded in stage '" +
                           std::string(stage) + "'");
  }

 private:
  bool limited_ = false;
  Clock::time_point end_{};
  double seconds_ = 0;
};

// The inputs a simulation reads besides its keys (parameter file, orbit files), resolved once at
// plan time: simulate() reads `content` instead of any file, so every rank uses exactly what rank 0
// read, and `identity` (by name, e.g. "parameters", "orbits") enters every key by its SHA-256, so a
// task's keys follow the content and never the path it was read from.
struct ResolvedInputs {
  std::map<std::string, std::string> content;
  std::map<std::string, std::string> identity;
  std::string parameters;  // canonical parameter text (provenance; what a refused resume compares)
  friend bool operator==(const ResolvedInputs&, const ResolvedInputs&) = default;
};

// Input of simulate(): the simulation keys only. noise_key seeds every noise stream: SHA-256 of the
// campaign seed, the seed index, the physical simulation keys and the input identities
// (campaign/plan.hpp), so no analysis setting, path or numerical method can change the noise.
struct SimSpec {
  Scenario values;
  std::string canonical;  // canonical text of `values`
  std::shared_ptr<const ResolvedInputs> inputs;
  std::uint64_t campaign_seed = 0;
  std::uint64_t seed_index = 0;
  Key noise_key;
  int attempt = 1;  // 1 for the first try, 2 for the first retry, ...
};

// Input of analyse(): the analysis keys of one variant. truth_key seeds the analysis-side draws
// (random true TTL coefficients, each use with its own stream name): SHA-256 of the campaign seed,
// the seed index and the truth keys only (KeySpec::truth), so estimators, λ, filter, basis and window
// never change the truth — and never a simulation noise stream.
struct AnalysisSpec {
  Scenario values;
  std::string canonical;
  std::uint64_t campaign_seed = 0;
  std::uint64_t seed_index = 0;
  Key truth_key;
  int attempt = 1;  // 1 for the first try, 2 for the first retry, ...
  // Bulk outputs the campaign stores for this task (storage.spectra_seeds/timeseries_seeds):
  // TaskResult::spectra and TaskResult::timeseries stay empty unless asked for.
  bool want_spectra = false;
  bool want_timeseries = false;
};

}  // namespace ttlsim::pipeline
