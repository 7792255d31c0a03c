#pragma once
// Counter-based noise streams (docs/architecture.md, "Keys and determinism").
//
// A stream is identified by (key, stream name), the key being two 64-bit words (a task's noise or
// truth key: the first 128 bits of its SHA-256, docs/campaign-spec.md "Keys"). Draw k of a stream is a
// pure function of that identity and of k: Random123 Philox4x64-10 with
//   key     = {word0, word1}
//   counter = {k / 4, fnv1a64(stream name), domain, 0}   domain 0: uniforms, 1: Gaussians
// and word k % 4 of the 4×64-bit output block (uniforms), or component k % 2 of the Box–Muller
// pair made from words 2·((k % 4)/2) and 2·((k % 4)/2) + 1 (Gaussians). The stream name lives in
// the counter rather than in the 128-bit key so that distinct (key, name) never share a
// Philox input (192 bits of identity do not fit in 128 key bits). The numbers of a stream thus
// never depend on other streams, on the order streams are drawn in, or on which rank draws them.
// uniform() and gaussian() share one draw index (position()), but their domains are disjoint, so a
// uniform and a Gaussian at the same index are independent.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace ttlsim {

// 64-bit FNV-1a hash (Fowler–Noll–Vo, offset basis 0xcbf29ce484222325, prime 0x100000001b3) of
// the bytes of s, continued from state h. Fixed forever: changing it changes every noise stream.
constexpr std::uint64_t fnv1a64(std::string_view s, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (const char ch : s) {
    h ^= static_cast<std::uint8_t>(ch);
    h *= 0x100000001b3ULL;
  }
  return h;
}

struct NoiseKey {
  std::uint64_t word0 = 0;
  std::uint64_t word1 = 0;
};

// Names the generator family of every stream; stored with every result (a change of generator
// changes every realisation, and campaigns refuse to pool results of different generators).
inline constexpr const char* noise_generator_id = "philox4x64-10+r123-boxmuller/fnv1a-stream-counter";

class NoiseStream {
 public:
  NoiseStream(NoiseKey key, std::string_view stream_name);

  // Uniform variate in the open interval (0, 1): ((w >> 12) + 1/2)·2⁻⁵², w the 64-bit word.
  double uniform();
  // Standard normal variate: r123::boxmuller on two 64-bit words.
  double gaussian();
  // Fills out with the next out.size() Gaussian variates (same numbers as repeated gaussian()).
  void gaussian(std::span<double> out);

  // Index of the next draw (number of variates drawn so far).
  std::uint64_t position() const { return position_; }

  // An independent stream named "<name>/<suffix>", starting at draw 0, with the same key:
  // NoiseStream(k, "a").substream("b") draws the same numbers as NoiseStream(k, "a/b").
  NoiseStream substream(std::string_view suffix) const;

  std::uint64_t name_hash() const { return name_hash_; }

 private:
  NoiseStream(NoiseKey key, std::uint64_t name_hash);
  using Words = std::array<std::uint64_t, 4>;
  using Normals = std::array<double, 4>;
  Words philox(std::uint64_t block, std::uint64_t domain) const;
  Normals normals(std::uint64_t block) const;

  NoiseKey key_;
  std::uint64_t name_hash_;
  std::uint64_t position_ = 0;
  // Last Philox block used by each domain (~0: none yet).
  std::uint64_t uniform_block_ = ~0ULL;
  std::uint64_t gaussian_block_ = ~0ULL;
  Words uniform_words_{};
  Normals gaussian_values_{};
};

}  // namespace ttlsim
