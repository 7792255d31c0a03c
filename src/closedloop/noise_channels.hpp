#pragma once
// The constellation's per-block noise draws (closedloop/constellation.cpp): white channels and the
// DWS readout noise with its two-sample look-ahead.
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "core/noise_stream.hpp"

namespace ttlsim::closedloop {

// White noise of one channel of one block: n samples of σ·N(0, 1); σ = 0 draws nothing.
struct WhiteChannel {
  NoiseStream stream;
  double sigma;
  std::vector<double> w;
  void fill(std::size_t n) {
    if (sigma == 0.0) {
      w.assign(n, 0.0);
      return;
    }
    w.resize(n);
    stream.gaussian(w);
    for (double& v : w) v *= sigma;
  }
};

// DWS readout noise, drawn two samples ahead so that its 5-point derivative is available: after
// fill(n) for the block starting at physics sample k0, w[j + 2] is the sample k0 + j, j ∈ [−2, n + 2).
// Draw d of the stream is sample d − 2, whatever the block split.
struct LookaheadChannel {
  NoiseStream stream;
  double sigma;
  std::vector<double> w;
  void fill(std::size_t n) {
    if (w.empty()) {
      w.assign(n + 4, 0.0);
      draw(std::span<double>(w));
      return;
    }
    std::array<double, 4> carry;
    std::copy(w.end() - 4, w.end(), carry.begin());
    w.resize(n + 4);
    std::copy(carry.begin(), carry.end(), w.begin());
    draw(std::span<double>(w).subspan(4));
  }
  void draw(std::span<double> out) {
    if (sigma == 0.0) {
      std::fill(out.begin(), out.end(), 0.0);
      return;
    }
    stream.gaussian(out);
    for (double& v : out) v *= sigma;
  }
  double value(std::size_t j) const { return w[j + 2]; }
  double rate(std::size_t j, double dt) const {
    return (-w[j + 4] + 8.0 * w[j + 3] - 8.0 * w[j + 1] + w[j]) / (12.0 * dt);
  }
};

}  // namespace ttlsim::closedloop
