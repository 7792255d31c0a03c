#include "dsp/decimator.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "dsp/vector_lanes.hpp"

namespace ttlsim::dsp {

DecimatingFir::DecimatingFir(std::vector<double> taps, int factor) : taps_(std::move(taps)), factor_(factor) {
  if (taps_.empty()) throw InputError("DecimatingFir: no taps, need at least one");
  if (factor_ < 1) throw InputError("DecimatingFir: factor = " + std::to_string(factor_) + ", must be >= 1");
  reversed_.assign(taps_.rbegin(), taps_.rend());
  symmetric_ = std::equal(taps_.begin(), taps_.end(), reversed_.begin());
  history_.assign(taps_.size() - 1, 0.0);
}

// Four interleaved partial sums (term index mod 4), combined in a fixed order: the same arithmetic
// for every output whatever the block split. A linear-phase filter, h[m] = h[L−1−m], pairs the two
// samples sharing a tap (half the multiplications).
double DecimatingFir::output(const double* x) const {
  const std::size_t l = taps_.size();
  double acc[4] = {0.0, 0.0, 0.0, 0.0};
  if (symmetric_) {
    const std::size_t half = l / 2;
    for (std::size_t m = 0; m < half; ++m) acc[m % 4] += reversed_[m] * (x[m] + x[l - 1 - m]);
    if (l % 2 == 1) acc[half % 4] += reversed_[half] * x[half];
  } else {
    for (std::size_t m = 0; m < l; ++m) acc[m % 4] += reversed_[m] * x[m];
  }
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // v4 values inside the kernel: no ABI crosses here
TTLSIM_LANE_KERNEL void DecimatingFir::output4(std::size_t r, double* y) const {
  const std::size_t l = taps_.size();
  const double* x = phase_.data() + r;
  const std::size_t* off = offset_.data();
  const double* tap = reversed_.data();
  // Term m goes to accumulator m mod 4, as in output(); named accumulators stay in registers.
  v4 a0 = {}, a1 = {}, a2 = {}, a3 = {};
  auto add_pair = [&](v4& a, std::size_t m) {
    a += tap[m] * (load4(x + off[m]) + load4(x + off[l - 1 - m]));
  };
  auto add_single = [&](v4& a, std::size_t m) { a += tap[m] * load4(x + off[m]); };
  auto acc = [&](std::size_t m) -> v4& { return m % 4 == 0 ? a0 : m % 4 == 1 ? a1 : m % 4 == 2 ? a2 : a3; };
  std::size_t m = 0;
  if (symmetric_) {
    const std::size_t half = l / 2;
    for (; m + 4 <= half; m += 4) {
      add_pair(a0, m);
      add_pair(a1, m + 1);
      add_pair(a2, m + 2);
      add_pair(a3, m + 3);
    }
    for (; m < half; ++m) add_pair(acc(m), m);
    if (l % 2 == 1) add_single(acc(half), half);
  } else {
    for (; m + 4 <= l; m += 4) {
      add_single(a0, m);
      add_single(a1, m + 1);
      add_single(a2, m + 2);
      add_single(a3, m + 3);
    }
    for (; m < l; ++m) add_single(acc(m), m);
  }
  const v4 sum = (a0 + a1) + (a2 + a3);
  std::memcpy(y, &sum, sizeof sum);
}
#pragma GCC diagnostic pop

void DecimatingFir::split_phases(std::size_t first) {
  const auto f = static_cast<std::size_t>(factor_);
  const std::size_t rows = (work_.size() - first + f - 1) / f;
  if (rows > stride_) {  // grows to the largest block once, then stays
    stride_ = rows;
    phase_.resize(f * stride_);
    offset_.resize(taps_.size());
    for (std::size_t j = 0; j < taps_.size(); ++j) offset_[j] = (j % f) * stride_ + j / f;
  }
  for (std::size_t p = 0; p < f; ++p) {
    double* row = phase_.data() + p * stride_;
    for (std::size_t i = first + p, r = 0; i < work_.size(); i += f, ++r) row[r] = work_[i];
  }
}

void DecimatingFir::push(std::span<const double> block, std::vector<double>& out) {
  const std::size_t h = taps_.size() - 1;
  // work_[i] holds x[consumed_ - h + i]: the history, then the block (kept between calls: no
  // allocation once it has reached the block size).
  work_.resize(h + block.size());
  std::copy(history_.begin(), history_.end(), work_.begin());
  std::copy(block.begin(), block.end(), work_.begin() + static_cast<std::ptrdiff_t>(h));

  // Only every factor-th filter output is kept, so only those are computed (the polyphase saving).
  const auto f = static_cast<std::uint64_t>(factor_);
  // First global index >= consumed_ that is a multiple of factor; its window x[n - L + 1 .. n]
  // starts at work_[n - consumed_], and output q's at work_[first + factor·q].
  const std::uint64_t n = (consumed_ + f - 1) / f * f;
  const std::uint64_t end = consumed_ + block.size();
  const std::size_t count = n < end ? static_cast<std::size_t>((end - n + f - 1) / f) : 0;
  const auto first = static_cast<std::size_t>(n - consumed_);
  const std::size_t begin = out.size();
  out.resize(begin + count);
  std::size_t q = 0;
  if (count >= 4) {
    split_phases(first);
    for (; q + 4 <= count; q += 4) output4(q, out.data() + begin + q);
  }
  for (; q < count; ++q) out[begin + q] = output(work_.data() + first + static_cast<std::size_t>(f) * q);
  std::copy(work_.end() - static_cast<std::ptrdiff_t>(h), work_.end(), history_.begin());
  consumed_ = end;
}

std::vector<double> DecimatingFir::push(std::span<const double> block) {
  std::vector<double> out;
  push(block, out);
  return out;
}

double DecimatingFir::delay_seconds(double fs_in) const {
  return 0.5 * static_cast<double>(taps_.size() - 1) / fs_in;
}

void DecimatingFir::reset() {
  std::fill(history_.begin(), history_.end(), 0.0);
  consumed_ = 0;
}

}  // namespace ttlsim::dsp
