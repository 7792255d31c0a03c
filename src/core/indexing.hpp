#pragma once
// Spacecraft, MOSA and link indexing (paper: Introduction, notation).
//
// MOSA ij sits on spacecraft i and receives light from spacecraft j; link ij is the light
// received at i, emitted by j (travel time τ_ij). The paper's order is {12, 13, 23, 21, 31, 32};
// the LISA Orbits/Constants file order is [12, 23, 31, 13, 32, 21] (map with from_file_order()).
// Left MOSAs are {12, 23, 31} (local index 1 in the dynamics), right MOSAs {13, 21, 32} (2).
#include <array>
#include <cstddef>
#include <string_view>

namespace ttlsim {

inline constexpr std::size_t n_sc = 3;
inline constexpr std::size_t n_mosa = 6;

// Index of a MOSA (= of a link) in the paper's order {12, 13, 23, 21, 31, 32}.
enum class Mosa : std::size_t { m12 = 0, m13 = 1, m23 = 2, m21 = 3, m31 = 4, m32 = 5 };

inline constexpr std::array<Mosa, n_mosa> all_mosas = {Mosa::m12, Mosa::m13, Mosa::m23,
                                                       Mosa::m21, Mosa::m31, Mosa::m32};

namespace detail {
inline constexpr std::array<int, n_mosa> receiver = {1, 1, 2, 2, 3, 3};  // spacecraft i of MOSA ij
inline constexpr std::array<int, n_mosa> emitter = {2, 3, 3, 1, 1, 2};   // spacecraft j of MOSA ij
inline constexpr std::array<std::string_view, n_mosa> names = {"12", "13", "23", "21", "31", "32"};
// File order [12, 23, 31, 13, 32, 21] expressed as paper indices.
inline constexpr std::array<std::size_t, n_mosa> file_to_paper = {0, 2, 4, 1, 5, 3};
}  // namespace detail

constexpr std::size_t index(Mosa m) { return static_cast<std::size_t>(m); }
constexpr Mosa mosa_at(std::size_t k) { return static_cast<Mosa>(k); }

// Spacecraft i (1-based) carrying MOSA ij.
constexpr int sc_of(Mosa m) { return detail::receiver[index(m)]; }
// Spacecraft j (1-based) that MOSA ij points to.
constexpr int remote_sc_of(Mosa m) { return detail::emitter[index(m)]; }
constexpr std::string_view name(Mosa m) { return detail::names[index(m)]; }

// MOSA ij from two 1-based spacecraft numbers i ≠ j.
constexpr Mosa mosa_of(int i, int j) {
  for (Mosa m : all_mosas)
    if (sc_of(m) == i && remote_sc_of(m) == j) return m;
  return Mosa::m12;  // unreachable for i ≠ j in 1..3
}

// ji: the MOSA at the other end of the link (sends the light that ij receives).
constexpr Mosa distant(Mosa m) { return mosa_of(remote_sc_of(m), sc_of(m)); }
// ik: the other MOSA on the same spacecraft.
constexpr Mosa adjacent(Mosa m) { return mosa_of(sc_of(m), 6 - sc_of(m) - remote_sc_of(m)); }
// Left MOSAs {12, 23, 31}: local index 1 in the dynamics, breathing half-angle +φ_b/2.
constexpr bool is_left(Mosa m) { return remote_sc_of(m) == sc_of(m) % 3 + 1; }
// Local MOSA index on its spacecraft: 0 for left ("1" in the paper), 1 for right ("2").
constexpr std::size_t local_index(Mosa m) { return is_left(m) ? 0 : 1; }
// The left (local 0) or right (local 1) MOSA of 1-based spacecraft i.
constexpr Mosa mosa_on(int i, std::size_t local) {
  const int left_remote = i % 3 + 1;
  return local == 0 ? mosa_of(i, left_remote) : mosa_of(i, 6 - i - left_remote);
}

// Paper index of the k-th entry of a LISA Orbits/Constants file array ([12,23,31,13,32,21]).
constexpr std::size_t paper_index_from_file_index(std::size_t k) { return detail::file_to_paper[k]; }
constexpr std::size_t file_index_from_paper_index(std::size_t p) {
  for (std::size_t k = 0; k < n_mosa; ++k)
    if (detail::file_to_paper[k] == p) return k;
  return 0;
}

// One value per spacecraft, indexed by 1-based spacecraft number via sc(i) or 0-based via [].
template <class T>
struct PerSc {
  std::array<T, n_sc> v{};
  T& operator[](std::size_t k) { return v[k]; }
  const T& operator[](std::size_t k) const { return v[k]; }
  T& sc(int i) { return v[static_cast<std::size_t>(i - 1)]; }
  const T& sc(int i) const { return v[static_cast<std::size_t>(i - 1)]; }
  auto begin() { return v.begin(); }
  auto end() { return v.end(); }
  auto begin() const { return v.begin(); }
  auto end() const { return v.end(); }
};

// One value per MOSA (= per link), in the paper's order.
template <class T>
struct PerMosa {
  std::array<T, n_mosa> v{};
  T& operator[](Mosa m) { return v[index(m)]; }
  const T& operator[](Mosa m) const { return v[index(m)]; }
  T& operator[](std::size_t k) { return v[k]; }
  const T& operator[](std::size_t k) const { return v[k]; }
  // Value of the MOSA at the far end of link m (ji for ij).
  T& distant(Mosa m) { return (*this)[ttlsim::distant(m)]; }
  const T& distant(Mosa m) const { return (*this)[ttlsim::distant(m)]; }
  // Value of the other MOSA on the same spacecraft (ik for ij).
  T& adjacent(Mosa m) { return (*this)[ttlsim::adjacent(m)]; }
  const T& adjacent(Mosa m) const { return (*this)[ttlsim::adjacent(m)]; }
  auto begin() { return v.begin(); }
  auto end() { return v.end(); }
  auto begin() const { return v.begin(); }
  auto end() const { return v.end(); }
};

// Reorder an array given in LISA-file order [12,23,31,13,32,21] into the paper's order.
template <class T>
PerMosa<T> from_file_order(const std::array<T, n_mosa>& file) {
  PerMosa<T> out;
  for (std::size_t k = 0; k < n_mosa; ++k) out[paper_index_from_file_index(k)] = file[k];
  return out;
}
template <class T>
std::array<T, n_mosa> to_file_order(const PerMosa<T>& paper) {
  std::array<T, n_mosa> out{};
  for (std::size_t k = 0; k < n_mosa; ++k) out[k] = paper[paper_index_from_file_index(k)];
  return out;
}

}  // namespace ttlsim
