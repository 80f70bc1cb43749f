// MortonPointIndex (methods/stage/common/morton_point_index.hpp): its order
// is a permutation of the points, its sorted copy follows it, and its k
// nearest and radius queries agree with a brute-force oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/random.hpp"
#include "methods/stage/common/morton_point_index.hpp"

using namespace tb;

TEST(StageMortonPointIndex, SortedCopyAndQueriesAgreeWithBruteForce) {
  Rng rng(11);
  std::vector<Vec3> pts;
  for (int i = 0; i < 2000; ++i) pts.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 0.1));
  const MortonPointIndex index(pts, 16);
  ASSERT_EQ(index.size(), pts.size());
  std::vector<std::uint32_t> order = index.order();
  for (std::size_t k = 0; k < pts.size(); ++k) EXPECT_EQ(index.sorted()[k], pts[order[k]]);
  std::sort(order.begin(), order.end());
  std::vector<std::uint32_t> all(pts.size());
  std::iota(all.begin(), all.end(), 0u);
  EXPECT_EQ(order, all);

  constexpr std::size_t k = 8;
  const double r2 = 0.01;
  std::vector<Neighbour> ball;
  for (std::size_t q = 0; q < pts.size(); q += 97) {
    std::vector<double> d2(pts.size());
    for (std::size_t j = 0; j < pts.size(); ++j) d2[j] = (pts[j] - pts[q]).squaredNorm();
    std::vector<double> sorted = d2;
    std::sort(sorted.begin(), sorted.end());
    std::uint32_t pos[k];
    double found[k];
    ASSERT_EQ(index.knn(pts[q], k, pos, found), k);
    for (std::size_t c = 0; c < k; ++c) {
      EXPECT_EQ(found[c], sorted[c]) << q << " " << c;
      EXPECT_EQ(found[c], d2[index.order()[pos[c]]]) << q << " " << c;
    }
    index.within(pts[q], r2, ball);
    const auto inside = static_cast<std::size_t>(std::count_if(d2.begin(), d2.end(), [&](double d) { return d < r2; }));
    EXPECT_EQ(ball.size(), inside) << q;
    for (const auto& [p, d] : ball) EXPECT_EQ(d, d2[index.order()[p]]);
  }
}
