#include "dsp/decimator.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace ttlsim::dsp {

DecimatingFir::DecimatingFir(std::vector<double> taps, int factor) : taps_(std::move(taps)), factor_(factor) {
  if (taps_.empty()) throw InputError("DecimatingFir: no taps, need at least one");
  if (factor_ < 1) throw InputError("DecimatingFir: factor = " + std::to_string(factor_) + ", must be >= 1");
  reversed_.assign(taps_.rbegin(), taps_.rend());
  history_.assign(taps_.size() - 1, 0.0);
}

std::vector<double> DecimatingFir::push(std::span<const double> block) {
  const std::size_t l = taps_.size();
  const std::size_t h = l - 1;
  std::vector<double> work(h + block.size());
  std::copy(history_.begin(), history_.end(), work.begin());
  std::copy(block.begin(), block.end(), work.begin() + static_cast<std::ptrdiff_t>(h));

  const auto f = static_cast<std::uint64_t>(factor_);
  // First global index >= consumed_ that is a multiple of factor.
  std::uint64_t n = (consumed_ + f - 1) / f * f;
  const std::uint64_t end = consumed_ + block.size();
  std::vector<double> out;
  out.reserve(block.size() / f + 1);
  for (; n < end; n += f) {
    // work[i] holds x[consumed_ - h + i]; the window x[n - L + 1 .. n] starts at i = n - consumed_.
    const double* x = work.data() + (n - consumed_);
    // Four interleaved partial sums (m mod 4), combined in a fixed order: the same arithmetic
    // for every output whatever the block split, and no serial dependency on one accumulator.
    double acc[4] = {0.0, 0.0, 0.0, 0.0};
    std::size_t m = 0;
    for (; m + 4 <= l; m += 4) {
      acc[0] += reversed_[m] * x[m];
      acc[1] += reversed_[m + 1] * x[m + 1];
      acc[2] += reversed_[m + 2] * x[m + 2];
      acc[3] += reversed_[m + 3] * x[m + 3];
    }
    for (; m < l; ++m) acc[m % 4] += reversed_[m] * x[m];
    out.push_back((acc[0] + acc[1]) + (acc[2] + acc[3]));
  }
  std::copy(work.end() - static_cast<std::ptrdiff_t>(h), work.end(), history_.begin());
  consumed_ = end;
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
