// The exact distance transform against brute force; grid ray casting against fine marching.
#include "maps/likelihood_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"
#include "maps/ray_cast.hpp"

namespace formsim {
namespace {

OccupancyMap randomMap(int w, int h, double fill, std::uint64_t seed, double res = 0.1) {
  RandomStream rng(seed);
  OccupancyMap m;
  m.resolution = res;
  m.origin = {-1.3, 0.7, 0.0};
  m.width = w;
  m.height = h;
  m.cells.resize(static_cast<std::size_t>(w) * h);
  for (auto& c : m.cells) {
    const double u = rng.uniform();
    c = u < fill ? 100 : u < fill + 0.1 ? -1 : 0;
  }
  return m;
}

TEST(LikelihoodField, EqualsBruteForceOnRandomMaps) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const OccupancyMap m = randomMap(37, 23, seed == 3 ? 0.002 : 0.03, seed);
    const double cap = 1.7;
    const LikelihoodField f(m, cap);
    for (int y = 0; y < m.height; ++y) {
      for (int x = 0; x < m.width; ++x) {
        double best = 1e300;
        for (int v = 0; v < m.height; ++v)
          for (int u = 0; u < m.width; ++u)
            if (m.occupied(u, v)) best = std::min(best, std::hypot(u - x, v - y) * m.resolution);
        ASSERT_NEAR(f.cellDistance(x, y), std::min(best, cap), 1e-6) << x << "," << y;
      }
    }
    // World lookups: a cell centre gives its cell; outside the map gives the cap.
    EXPECT_FLOAT_EQ(f.distance(m.cellCenter(5, 7)), f.cellDistance(5, 7));
    EXPECT_EQ(f.distance({-100.0, 0.0}), cap);
  }
}

TEST(LikelihoodField, EmptyMapIsMaxDistanceEverywhere) {
  OccupancyMap m;
  m.width = 5;
  m.height = 4;
  m.cells.assign(20, 0);
  const LikelihoodField f(m, 2.0);
  for (float d : f.distances()) EXPECT_EQ(d, 2.0f);
}

TEST(GridRayCaster, MatchesExactSlabIntersection) {
  const OccupancyMap m = randomMap(120, 90, 0.008, 7);
  const GridRayCaster caster(m);
  RandomStream rng(11);
  int hits = 0;
  for (int k = 0; k < 400; ++k) {
    const Vec2 o = m.cellCenter(static_cast<int>(rng.below(120)), static_cast<int>(rng.below(90)));
    const double a = rng.uniform(-3.14159, 3.14159);
    const auto [ocx, ocy] = m.worldToCell(o);
    if (m.occupied(ocx, ocy)) continue;
    const double max_range = 9.0;
    // Exact and independent: the nearest slab intersection with any occupied cell's square.
    double expect = max_range;
    const Vec2 d{std::cos(a), std::sin(a)};
    for (int v = 0; v < m.height; ++v) {
      for (int u = 0; u < m.width; ++u) {
        if (!m.occupied(u, v)) continue;
        const Vec2 lo = m.mapToWorld({u * m.resolution, v * m.resolution});
        const Vec2 hi = lo + Vec2{m.resolution, m.resolution};
        double t0 = 0.0, t1 = max_range;
        for (int ax = 0; ax < 2; ++ax) {
          if (d[ax] == 0.0) continue;
          double ta = (lo[ax] - o[ax]) / d[ax], tb = (hi[ax] - o[ax]) / d[ax];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        if (t0 <= t1) expect = std::min(expect, t0);
      }
    }
    const double got = caster.cast(o, a, max_range);
    if (expect < max_range) ++hits;
    ASSERT_NEAR(got, expect, 1e-9) << "ray " << k;
  }
  EXPECT_GT(hits, 100);
}

}  // namespace
}  // namespace formsim
