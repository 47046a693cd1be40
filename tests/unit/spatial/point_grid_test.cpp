// PointGrid gives what comparing every pair gives: nearestOther bit for bit, forEachWithin every
// point in range; on crowds, lines, coincident points and far outliers, rebuilt tick after tick.
#include "spatial/point_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <vector>

namespace formsim {
namespace {

double bruteNearest(const std::vector<Vec2>& p, std::size_t self, double bound) {
  double best = bound;
  for (std::size_t j = 0; j < p.size(); ++j)
    if (j != self) best = std::min(best, (p[self] - p[j]).norm());
  return best;
}

void expectSame(const std::vector<Vec2>& p, double radius) {
  PointGrid grid;
  grid.build(p);
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Fixed bounds, and bounds at the nearest point's distance: just above it (the point must
    // be found), at it and just below (the bound is the answer).
    const double nearest = bruteNearest(p, i, inf);
    for (double bound : {inf, 1.0, 0.3, std::nextafter(nearest, inf), nearest,
                         std::nextafter(nearest, 0.0), 1.01 * nearest}) {
      const double a = bruteNearest(p, i, bound), b = grid.nearestOther(i, bound);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b))
          << "point " << i << " bound " << bound;
    }
    std::set<std::size_t> seen;
    grid.forEachWithin(p[i], radius, [&](std::size_t j) { seen.insert(j); });
    for (std::size_t j = 0; j < p.size(); ++j)
      if ((p[j] - p[i]).norm() <= radius) {
        ASSERT_TRUE(seen.count(j)) << i << " misses " << j;
      }
    // The runs name the same points through order(), each once, in increasing position.
    std::vector<std::size_t> through_runs;
    std::uint32_t last_end = 0;
    grid.forEachRunWithin(p[i], radius, [&](std::uint32_t begin, std::uint32_t end) {
      ASSERT_LT(begin, end);
      ASSERT_LE(last_end, begin);
      last_end = end;
      for (std::uint32_t k = begin; k < end; ++k) through_runs.push_back(grid.order()[k]);
    });
    EXPECT_EQ(std::set<std::size_t>(through_runs.begin(), through_runs.end()), seen);
    EXPECT_EQ(through_runs.size(), seen.size());
  }
  // order() holds every point once.
  std::vector<std::uint32_t> order(grid.order().begin(), grid.order().end());
  std::sort(order.begin(), order.end());
  ASSERT_EQ(order.size(), p.size());
  for (std::size_t k = 0; k < order.size(); ++k) ASSERT_EQ(order[k], k);
}

TEST(PointGrid, SameAsEveryPairOnRandomCrowds) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  std::normal_distribution<double> cluster(0.0, 0.2);
  PointGrid reused;
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Vec2> p;
    const int n = 2 + trial * 13;
    for (int k = 0; k < n; ++k)
      p.push_back(k % 3 == 0 ? Vec2(cluster(rng), cluster(rng)) : Vec2(u(rng), u(rng)));
    if (trial % 4 == 0) p.push_back(Vec2(9000.0, -9000.0));  // an outlier stretches the grid
    if (trial % 5 == 0) p.push_back(p.front());              // two robots at one point
    expectSame(p, 2.5);
    // The same grid object rebuilt for each tick gives the same answers.
    reused.build(p);
    for (std::size_t i = 0; i < p.size(); ++i)
      ASSERT_EQ(reused.nearestOther(i, 1e300), bruteNearest(p, i, 1e300));
  }
}

TEST(PointGrid, LinesAndSinglePoints) {
  std::vector<Vec2> line;
  for (int k = 0; k < 200; ++k) line.push_back(Vec2(0.7 * k, 0.0));  // a platoon
  expectSame(line, 1.0);
  expectSame({Vec2(1, 1)}, 1.0);
  const std::vector<Vec2> alone{Vec2(1, 1)};  // outlives the grid's queries
  PointGrid g;
  g.build(alone);
  EXPECT_EQ(g.nearestOther(0, 5.0), 5.0);  // nobody else: the bound
}

}  // namespace
}  // namespace formsim
