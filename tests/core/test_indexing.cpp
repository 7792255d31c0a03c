#include <gtest/gtest.h>

#include "core/indexing.hpp"

using namespace ttlsim;

TEST(Indexing, PaperOrderAndNames) {
  const char* expected[] = {"12", "13", "23", "21", "31", "32"};
  for (std::size_t k = 0; k < n_mosa; ++k) EXPECT_EQ(name(mosa_at(k)), expected[k]);
}

TEST(Indexing, DistantAndAdjacentAreInvolutions) {
  for (Mosa m : all_mosas) {
    EXPECT_EQ(distant(distant(m)), m);
    EXPECT_EQ(adjacent(adjacent(m)), m);
    EXPECT_NE(adjacent(m), m);
    EXPECT_EQ(sc_of(distant(m)), remote_sc_of(m));
    EXPECT_EQ(sc_of(adjacent(m)), sc_of(m));
    // Exactly one of a spacecraft's two MOSAs is left.
    EXPECT_NE(is_left(m), is_left(adjacent(m)));
    // The distant MOSA of a left MOSA is a right MOSA (12 ↔ 21).
    EXPECT_NE(is_left(m), is_left(distant(m)));
  }
}

TEST(Indexing, FileOrderRoundTrip) {
  // LISA Orbits files store links as [12, 23, 31, 13, 32, 21].
  const std::array<int, 6> file = {12, 23, 31, 13, 32, 21};
  const PerMosa<int> paper = from_file_order(file);
  const int expected[] = {12, 13, 23, 21, 31, 32};
  for (std::size_t k = 0; k < n_mosa; ++k) EXPECT_EQ(paper[k], expected[k]);
  EXPECT_EQ(to_file_order(paper), file);
}

TEST(Indexing, PerMosaAccessors) {
  PerMosa<int> p;
  for (Mosa m : all_mosas) p[m] = 10 * sc_of(m) + remote_sc_of(m);
  EXPECT_EQ(p.distant(Mosa::m13), 31);
  EXPECT_EQ(p.adjacent(Mosa::m21), 23);
  PerSc<double> s;
  s.sc(3) = 1.5;
  EXPECT_EQ(s[2], 1.5);
}
