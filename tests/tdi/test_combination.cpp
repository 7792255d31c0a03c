// Symbolic checks: chain notation, the factorised X equals the paper's Eq. def-tdi-operator term
// by term, Y and Z are its cyclic permutations, ξ/η are the PyTDI combinations.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tdi/combination.hpp"
#include "tdi/intermediary.hpp"
#include "tdi/michelson.hpp"

namespace ttlsim::tdi {
namespace {

std::size_t link(const char* ij) { return index(chain(ij).front()); }

// Build a combination from (factor, chain string, link string) written as in the paper.
struct PaperTerm {
  double f;
  std::string chain;
  std::string input;
};
Combination from_paper(const std::vector<PaperTerm>& ts) {
  Combination c;
  for (const auto& t : ts) c.terms.push_back({t.f, chain(t.chain), link(t.input.c_str())});
  return c.simplify();
}

// Substitute spacecraft digits 1→2→3→1 `times` times (string-level, independent of the code's
// permutation of Mosa values).
std::string cyc(std::string s, int times) {
  for (int t = 0; t < times; ++t)
    for (char& ch : s) ch = ch == '3' ? '1' : static_cast<char>(ch + 1);
  return s;
}

// Eq. def-tdi-operator, expanded: (1 − D121 − D12131 + D1312121)(η13 + D13 η31)
//                                − (1 − D131 − D13121 + D1213131)(η12 + D12 η21).
std::vector<PaperTerm> paper_x(int times) {
  std::vector<PaperTerm> ts;
  const std::vector<std::pair<double, std::string>> p2 = {
      {1, ""}, {-1, "121"}, {-1, "12131"}, {1, "1312121"}};
  const std::vector<std::pair<double, std::string>> p1 = {
      {1, ""}, {-1, "131"}, {-1, "13121"}, {1, "1213131"}};
  for (const auto& [f, c] : p2) {
    ts.push_back({f, cyc(c, times), cyc("13", times)});
    // D_c D_13 η31: the chain c followed by link 13 ("121" + "13" → "1213").
    ts.push_back({f, cyc(c.empty() ? "13" : c + "3", times), cyc("31", times)});
  }
  for (const auto& [f, c] : p1) {
    ts.push_back({-f, cyc(c, times), cyc("12", times)});
    ts.push_back({-f, cyc(c.empty() ? "12" : c + "2", times), cyc("21", times)});
  }
  return ts;
}

TEST(Combination, ChainNotation) {
  const Chain c = chain("13121");
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], Mosa::m13);
  EXPECT_EQ(c[1], Mosa::m31);
  EXPECT_EQ(c[2], Mosa::m12);
  EXPECT_EQ(c[3], Mosa::m21);
  EXPECT_EQ(chain_name(c), "13121");
  EXPECT_TRUE(chain("").empty());
  EXPECT_THROW(chain("1"), std::invalid_argument);
  EXPECT_THROW(chain("113"), std::invalid_argument);
  EXPECT_THROW(chain("142"), std::invalid_argument);
}

TEST(Combination, AlgebraMergesAndDelays) {
  const Combination a = input(0) + delayed(chain("12"), input(3, 2.0));
  const Combination b = delayed(chain("131"), a) - a + a;
  ASSERT_EQ(b.terms.size(), 2u);
  EXPECT_EQ(chain_name(b.terms[1].chain).size() + chain_name(b.terms[0].chain).size(), 3u + 4u);
  EXPECT_TRUE((a - a).terms.empty());
}

TEST(Combination, FactorisedXIsPaperEquation) {
  const Combination x = michelson_x();
  EXPECT_EQ(x.terms.size(), 16u);
  EXPECT_EQ(x.terms, from_paper(paper_x(0)).terms);
}

TEST(Combination, YAndZAreCyclicPermutations) {
  EXPECT_EQ(permuted(michelson_x(), 1).terms, from_paper(paper_x(1)).terms);
  EXPECT_EQ(permuted(michelson_x(), 2).terms, from_paper(paper_x(2)).terms);
  // Y contains η21 undelayed with +1 and η23 undelayed with −1 (substitution in the paper's X).
  const auto y = permuted(michelson_x(), 1);
  bool has21 = false, has23 = false;
  for (const auto& t : y.terms) {
    if (t.chain.empty() && t.input == index(Mosa::m21)) has21 = t.factor == 1.0;
    if (t.chain.empty() && t.input == index(Mosa::m23)) has23 = t.factor == -1.0;
  }
  EXPECT_TRUE(has21 && has23);
}

TEST(Combination, IntermediateVariablesAsInNotes) {
  auto in = [](Beatnote b, const char* ij) { return beatnote_input(b, chain(ij).front()); };
  // ξ_12 = ISI_12 + ½(RFI_12 − TMI_12) + ½ D_12(RFI_21 − TMI_21)
  Combination xi;
  xi.terms = {{1.0, {}, in(Beatnote::isi, "12")},
              {0.5, {}, in(Beatnote::rfi, "12")},
              {-0.5, {}, in(Beatnote::tmi, "12")},
              {0.5, chain("12"), in(Beatnote::rfi, "21")},
              {-0.5, chain("12"), in(Beatnote::tmi, "21")}};
  EXPECT_EQ(xi_combination(Mosa::m12).terms, xi.simplify().terms);
  // η_12 = ξ_12 + ½ D_12(RFI_21 − RFI_23): the RFI_21 halves add up to one.
  Combination eta12 = xi;
  eta12.terms.push_back({0.5, chain("12"), in(Beatnote::rfi, "21")});
  eta12.terms.push_back({-0.5, chain("12"), in(Beatnote::rfi, "23")});
  EXPECT_EQ(eta_combination(Mosa::m12).terms, eta12.simplify().terms);
  // η_13 = ξ_13 + ½(RFI_12 − RFI_13) (right MOSA: no delay).
  Combination eta13 = xi_combination(Mosa::m13);
  eta13.terms.push_back({0.5, {}, in(Beatnote::rfi, "12")});
  eta13.terms.push_back({-0.5, {}, in(Beatnote::rfi, "13")});
  EXPECT_EQ(eta_combination(Mosa::m13).terms, eta13.simplify().terms);
  // η_31 (left): ½ D_31(RFI_13 − RFI_12); η_32 (right): ½(RFI_31 − RFI_32).
  Combination eta31 = xi_combination(Mosa::m31);
  eta31.terms.push_back({0.5, chain("31"), in(Beatnote::rfi, "13")});
  eta31.terms.push_back({-0.5, chain("31"), in(Beatnote::rfi, "12")});
  EXPECT_EQ(eta_combination(Mosa::m31).terms, eta31.simplify().terms);
  Combination eta32 = xi_combination(Mosa::m32);
  eta32.terms.push_back({0.5, {}, in(Beatnote::rfi, "31")});
  eta32.terms.push_back({-0.5, {}, in(Beatnote::rfi, "32")});
  EXPECT_EQ(eta_combination(Mosa::m32).terms, eta32.simplify().terms);
}

}  // namespace
}  // namespace ttlsim::tdi
