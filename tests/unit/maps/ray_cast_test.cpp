// GridRayCaster::hitBound: the distance within which every ray from a point of a closed room
// returns, checked against the caster itself; open regions have none.
#include "maps/ray_cast.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/random.hpp"

namespace formsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A w x h grid of free cells with a one-cell wall around [x0, x1] x [y0, y1] (cells), random
// occupied and unknown cells inside it, and free space outside it up to the grid's edge.
OccupancyMap roomInGrid(int w, int h, int x0, int y0, int x1, int y1, std::uint64_t seed) {
  RandomStream rng(seed);
  OccupancyMap m;
  m.resolution = 0.05;
  m.origin = {-1.0, 2.0, 0.3};
  m.width = w;
  m.height = h;
  m.cells.assign(static_cast<std::size_t>(w) * h, 0);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const bool wall = x == x0 || x == x1 || y == y0 || y == y1;
      const double u = rng.uniform();
      m.cells[m.index(x, y)] = wall ? 100 : u < 0.01 ? 100 : u < 0.1 ? -1 : 0;
    }
  return m;
}

// A random point (map frame, m) strictly inside cell (x, y).
Vec2 inCell(int x, int y, double res, RandomStream& rng) {
  return {(x + rng.uniform(0.01, 0.99)) * res, (y + rng.uniform(0.01, 0.99)) * res};
}

TEST(GridRayCaster, EveryRayFromAClosedRoomReturnsWithinItsBound) {
  RandomStream rng(3);
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const int x0 = 10 + static_cast<int>(seed), y0 = 7, x1 = 140, y1 = 100;
    const OccupancyMap m = roomInGrid(160, 120, x0, y0, x1, y1, seed);
    const GridRayCaster caster(m);
    for (int k = 0; k < 300; ++k) {
      const int x = x0 + 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(x1 - x0 - 1)));
      const int y = y0 + 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(y1 - y0 - 1)));
      if (m.occupied(x, y)) continue;
      const Vec2 o = inCell(x, y, m.resolution, rng);
      const double bound = caster.hitBound(o.x(), o.y());
      ASSERT_LT(bound, kInf);
      // Bounded by the room's diagonal (its box grown by a cell, and a cell for rounding).
      ASSERT_LE(bound, (std::hypot(x1 - x0 + 3.0, y1 - y0 + 3.0) + 1.0) * m.resolution + 1e-6);
      for (int a = 0; a < 64; ++a) {
        const double angle = rng.uniform(-std::numbers::pi, std::numbers::pi);
        const double r = caster.castMap(o.x(), o.y(), std::cos(angle), std::sin(angle), 1e3);
        ASSERT_LT(r, bound) << "seed " << seed << " cell " << x << ", " << y;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 60000);
}

TEST(GridRayCaster, AnOpenRegionHasNoBound) {
  OccupancyMap m = roomInGrid(80, 60, 10, 10, 70, 50, 9);
  {
    const GridRayCaster caster(m);
    EXPECT_LT(caster.hitBound(40 * m.resolution, 30 * m.resolution), kInf);
    // Outside the room the free space reaches the grid's edge; off the grid is open too.
    EXPECT_EQ(caster.hitBound(5 * m.resolution, 5 * m.resolution), kInf);
    EXPECT_EQ(caster.hitBound(-0.01, 1.0), kInf);
    EXPECT_EQ(caster.hitBound(1.0, 60 * m.resolution + 0.01), kInf);
  }
  // A door: one wall cell free. Rays leave through it.
  m.cells[m.index(70, 30)] = 0;
  {
    const GridRayCaster caster(m);
    const Vec2 o{40.5 * m.resolution, 30.5 * m.resolution};
    EXPECT_EQ(caster.hitBound(o.x(), o.y()), kInf);
    EXPECT_EQ(caster.castMap(o.x(), o.y(), 1.0, 0.0, 1e3), 1e3);
  }
  // A gap that free cells cross only corner to corner counts as open (8-connected regions):
  // (70, 30) in the wall is free, walled in on its west and east, so the room's (69, 29) meets
  // it and it meets the outside's (71, 31) only at corners.
  m.cells[m.index(70, 30)] = 0;
  m.cells[m.index(69, 30)] = 100;
  m.cells[m.index(71, 30)] = 100;
  m.cells[m.index(69, 29)] = 0;
  m.cells[m.index(69, 31)] = 0;
  {
    const GridRayCaster caster(m);
    EXPECT_EQ(caster.hitBound(40.5 * m.resolution, 30.5 * m.resolution), kInf);
  }
}

TEST(GridRayCaster, ARayFromAnOccupiedCellHitsAtOnce) {
  const OccupancyMap m = roomInGrid(80, 60, 10, 10, 70, 50, 9);
  const GridRayCaster caster(m);
  const Vec2 o{10.5 * m.resolution, 30.5 * m.resolution};  // in the west wall
  ASSERT_TRUE(m.occupied(10, 30));
  EXPECT_LE(caster.hitBound(o.x(), o.y()), 1.001 * m.resolution);
  EXPECT_EQ(caster.castMap(o.x(), o.y(), 1.0, 0.0, 1e3), 0.0);
}

}  // namespace
}  // namespace formsim
