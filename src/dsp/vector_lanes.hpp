#pragma once
// Four doubles in one GCC vector (SSE2 pairs on the baseline ISA, one register in the AVX2 clone),
// for kernels in which lane q only ever combines values of its own output or sample, in the scalar
// order: the vector kernel then gives the scalar bits. The build's -ffp-contract=off keeps GCC from
// fusing multiply-adds in a clone whose target has FMA.
#include <cstring>

namespace ttlsim::dsp {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // inlined internal helper: no ABI crosses here
using v4 = double __attribute__((vector_size(32)));
[[gnu::always_inline]] inline v4 load4(const double* p) {
  v4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store4(double* p, const v4& v) { std::memcpy(p, &v, sizeof v); }
#pragma GCC diagnostic pop

}  // namespace ttlsim::dsp

// Clone a lane kernel for AVX2 and choose at load time (tests compare it with the scalar path);
// not under AddressSanitizer, which does not support ifunc dispatch.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define TTLSIM_LANE_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define TTLSIM_LANE_KERNEL
#endif
