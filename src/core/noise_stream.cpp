#include "core/noise_stream.hpp"

#include <Random123/philox.h>

#include <Random123/boxmuller.hpp>

namespace ttlsim {

namespace {
constexpr std::uint64_t domain_uniform = 0;
constexpr std::uint64_t domain_gaussian = 1;
}  // namespace

NoiseStream::NoiseStream(NoiseKey key, std::string_view stream_name)
    : NoiseStream(key, fnv1a64(stream_name)) {}

NoiseStream::NoiseStream(NoiseKey key, std::uint64_t name_hash) : key_(key), name_hash_(name_hash) {}

NoiseStream NoiseStream::substream(std::string_view suffix) const {
  return NoiseStream(key_, fnv1a64(suffix, fnv1a64("/", name_hash_)));
}

NoiseStream::Words NoiseStream::philox(std::uint64_t block, std::uint64_t domain) const {
  r123::Philox4x64 rng;  // Philox4x64-10
  const r123::Philox4x64::ctr_type ctr = {{block, name_hash_, domain, 0}};
  const r123::Philox4x64::key_type key = {{key_.word0, key_.word1}};
  const auto out = rng(ctr, key);
  return {out[0], out[1], out[2], out[3]};
}

NoiseStream::Normals NoiseStream::normals(std::uint64_t block) const {
  const Words w = philox(block, domain_gaussian);
  const r123::double2 a = r123::boxmuller(w[0], w[1]);
  const r123::double2 b = r123::boxmuller(w[2], w[3]);
  return {a.x, a.y, b.x, b.y};
}

double NoiseStream::uniform() {
  const std::uint64_t block = position_ / 4;
  if (block != uniform_block_) {
    uniform_words_ = philox(block, domain_uniform);
    uniform_block_ = block;
  }
  const std::uint64_t w = uniform_words_[position_ % 4];
  ++position_;
  // 52 random bits on the midpoints of a 2⁻⁵² grid: exact, never 0 or 1.
  return (static_cast<double>(w >> 12) + 0.5) * 0x1p-52;
}

double NoiseStream::gaussian() {
  const std::uint64_t block = position_ / 4;
  if (block != gaussian_block_) {
    gaussian_values_ = normals(block);
    gaussian_block_ = block;
  }
  return gaussian_values_[position_++ % 4];
}

void NoiseStream::gaussian(std::span<double> out) {
  std::size_t i = 0;
  const std::size_t n = out.size();
  while (i < n && position_ % 4 != 0) out[i++] = gaussian();
  // Whole blocks without touching the cache.
  for (; i + 4 <= n; i += 4) {
    const Normals g = normals(position_ / 4);
    out[i] = g[0];
    out[i + 1] = g[1];
    out[i + 2] = g[2];
    out[i + 3] = g[3];
    position_ += 4;
  }
  while (i < n) out[i++] = gaussian();
}

}  // namespace ttlsim
