#pragma once
// Wall seconds for stage timings and progress reports, on the steady clock (never jumps).
#include <chrono>

namespace ttlsim {

using SteadyClock = std::chrono::steady_clock;

inline double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

}  // namespace ttlsim
