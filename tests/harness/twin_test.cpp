// harness/twin.hpp on constructed selections: rankings that agree, that are
// reversed, a method on one side only, verdicts oriented across sides, and
// the signed errors from the rows.
#include "harness/twin.hpp"

#include <cmath>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"

namespace tb {
namespace {

using ::testing::HasSubstr;

// A selection of `trait` ranking `order` (best first, one group each unless
// `groups` says), with pairs (order[i], order[j]) carrying `verdict(i, j)`.
TraitSelection selection(const std::vector<std::string>& order, const std::vector<int>& groups,
                         const std::function<std::string(std::size_t, std::size_t)>& verdict,
                         Trait trait = Trait::LeafArea) {
  TraitSelection s;
  s.trait = trait;
  s.scored = 24;
  s.clusters = 4;
  for (std::size_t i = 0; i < order.size(); ++i) {
    SelectRank r;
    r.method = order[i];
    r.rank = static_cast<int>(i + 1);
    r.group = groups.empty() ? static_cast<int>(i + 1) : groups[i];
    r.n = 24;
    r.mae = 0.001 * static_cast<double>(i + 1);
    r.mape = 10.0 * static_cast<double>(i + 1);
    s.ranking.push_back(r);
  }
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      SelectPair p;
      p.a = order[i];
      p.b = order[j];
      p.verdict = verdict(i, j);
      s.pairs.push_back(p);
    }
  return s;
}

std::string a_better(std::size_t, std::size_t) { return "a_better"; }

TEST(Twin, IdenticalRankingsGiveTauOneAndAgreeingVerdicts) {
  const auto real = selection({"area.a", "area.b", "area.c", "area.d"}, {}, a_better);
  const auto t = compare_twin({real}, {}, {real}, {}).front();
  EXPECT_EQ(t.common, 4u);
  EXPECT_DOUBLE_EQ(t.tau, 1.0);
  EXPECT_NEAR(t.tau_p, 2.0 / 24.0, 1e-15);  // itself and its reverse of 4! orderings
  EXPECT_TRUE(t.same_best);
  EXPECT_TRUE(t.best_in_synthetic_group1);
  EXPECT_EQ(t.agree, 6u);
  EXPECT_EQ(t.contradict + t.differ + t.both_undecided, 0u);
  for (const auto& m : t.methods) EXPECT_DOUBLE_EQ(m.mae_real - m.mae_synthetic, 0.0);
}

TEST(Twin, AReversedRankingContradictsEveryDecidedPair) {
  const auto real = selection({"area.a", "area.b", "area.c"}, {}, a_better);
  const auto synth = selection({"area.c", "area.b", "area.a"}, {}, a_better);
  const auto t = compare_twin({real}, {}, {synth}, {}).front();
  EXPECT_DOUBLE_EQ(t.tau, -1.0);
  EXPECT_FALSE(t.same_best);
  EXPECT_FALSE(t.best_in_synthetic_group1);
  EXPECT_EQ(t.contradict, 3u);
  // Oriented the real way: a vs b, where the twin says b (its a) is better.
  EXPECT_EQ(t.pairs.front().a, "area.a");
  EXPECT_EQ(t.pairs.front().verdict_real, "a_better");
  EXPECT_EQ(t.pairs.front().verdict_synthetic, "b_better");
  // The methods in real rank order, with the twin's ranks beside.
  EXPECT_EQ(t.methods.front().method, "area.a");
  EXPECT_EQ(t.methods.front().rank_synthetic, 3);
}

TEST(Twin, UndecidedOnOneSideDiffersAndAMethodOnOneSideIsLeftOut) {
  const auto real = selection({"area.a", "area.b", "area.only_real"}, {1, 1, 2},
                              [](std::size_t, std::size_t) { return std::string("undecided"); });
  const auto synth = selection({"area.b", "area.a"}, {1, 2}, a_better);
  const auto t = compare_twin({real}, {}, {synth}, {}).front();
  EXPECT_EQ(t.common, 2u);
  EXPECT_DOUBLE_EQ(t.tau, -1.0);
  EXPECT_DOUBLE_EQ(t.tau_p, 1.0);  // two methods: no ordering is more extreme than another
  ASSERT_EQ(t.pairs.size(), 1u);
  EXPECT_EQ(t.pairs[0].agreement, "differ");
  EXPECT_EQ(t.pairs[0].verdict_synthetic, "b_better");
  ASSERT_EQ(t.methods.size(), 3u);
  EXPECT_EQ(t.methods[2].method, "area.only_real");
  EXPECT_EQ(t.methods[2].rank_synthetic, 0);
  EXPECT_TRUE(std::isnan(t.methods[2].mae_synthetic));
  // Not its best, not in its group 1.
  EXPECT_FALSE(t.same_best);
  EXPECT_FALSE(t.best_in_synthetic_group1);
  const std::string md = twin_markdown({t}, {"context line"});
  EXPECT_THAT(md, HasSubstr("context line"));
  EXPECT_THAT(md, HasSubstr("| area.only_real | 3 | – |"));
  EXPECT_THAT(twin_json({t}), HasSubstr("\"agreement\": \"differ\""));
}

TEST(Twin, PairsUndecidedOnBothSidesAreNotCountedAsAgreement) {
  const auto undecided = [](std::size_t, std::size_t) { return std::string("undecided"); };
  const auto real = selection({"area.a", "area.b", "area.c"}, {1, 1, 1}, undecided);
  const auto t = compare_twin({real}, {}, {real}, {}).front();
  EXPECT_EQ(t.agree, 0u);
  EXPECT_EQ(t.both_undecided, 3u);
  EXPECT_EQ(t.pairs[0].agreement, "both_undecided");
}

TEST(Twin, SignedErrorsShowATwinThatErrsTheOtherWay) {
  const auto sel = selection({"area.a"}, {}, a_better);
  const auto row = [](double estimate, double truth) {
    ResultRow r;
    r.sample_id = "s";
    r.method = "area.a";
    r.trait = Trait::LeafArea;
    r.ok = true;
    r.estimate = estimate;
    r.truth = truth;
    return r;
  };
  // Real: 10 % under; synthetic: 10 % over; the same MAPE.
  const auto t = compare_twin({sel}, {row(0.009, 0.01), row(0.018, 0.02)}, {sel}, {row(0.011, 0.01), row(0.022, 0.02)})
                     .front();
  EXPECT_NEAR(t.methods[0].signed_real, -10.0, 1e-9);
  EXPECT_NEAR(t.methods[0].signed_synthetic, 10.0, 1e-9);
  EXPECT_NEAR(t.methods[0].bias_real, -0.0015, 1e-12);
  EXPECT_NEAR(t.methods[0].bias_synthetic, 0.0015, 1e-12);
}

TEST(Twin, ATraitOnOneSideOnlyIsRefused) {
  const auto area = selection({"area.a"}, {}, a_better);
  const auto length = selection({"lw.a"}, {}, a_better, Trait::LeafLength);
  EXPECT_THROW((void)compare_twin({area}, {}, {length}, {}), Error);
  try {
    (void)compare_twin({area, length}, {}, {area}, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("trait leaf_length was selected on the real data but not on the synthetic twin"));
  }
}

}  // namespace
}  // namespace tb
