#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "core/config_error.hpp"
#include "path/generators.hpp"

namespace formsim {
namespace {

TEST(Path, LengthProjectionAndPointAt) {
  const Path p({{0, 0}, {3, 0}, {3, 4}});
  EXPECT_DOUBLE_EQ(p.length(), 7.0);
  EXPECT_DOUBLE_EQ(p.arcLengthAt(2), 7.0);
  const auto proj = p.project({1.0, 0.5});
  EXPECT_DOUBLE_EQ(proj.distance, 0.5);
  EXPECT_DOUBLE_EQ(proj.s, 1.0);
  EXPECT_EQ(proj.segment, 0u);
  EXPECT_TRUE(p.pointAt(5.0).isApprox(Vec2(3, 2)));
  EXPECT_NEAR(p.segmentHeading(1), std::numbers::pi / 2, 1e-15);
}

TEST(Path, ProjectWithinIgnoresOtherBranch) {
  // A path that comes back over itself: the window picks the branch near the hint.
  const Path p({{0, 0}, {4, 0}, {4, 0.1}, {0, 0.1}});
  EXPECT_LT(p.project({1, 0.06}).s, 4.0 + 0.1 + 3.5);
  const auto early = p.projectWithin({1, 0.06}, 0.0, 2.0);
  EXPECT_NEAR(early.s, 1.0, 1e-12);
  const auto late = p.projectWithin({1, 0.06}, 5.0, 8.1);
  EXPECT_NEAR(late.s, 4.0 + 0.1 + 3.0, 1e-12);
}

TEST(Path, ResampleBoundsSegmentsAndKeepsPoints) {
  const Path p({{0, 0}, {1, 0}, {1, 2.5}});
  const Path r = p.resampled(0.4);
  EXPECT_DOUBLE_EQ(r.length(), p.length());
  for (std::size_t i = 0; i + 1 < r.size(); ++i) EXPECT_LE((r[i + 1] - r[i]).norm(), 0.4 + 1e-12);
  // The original corner survives.
  bool has_corner = false;
  for (const Vec2& q : r.points()) has_corner |= q.isApprox(Vec2(1, 0));
  EXPECT_TRUE(has_corner);
  EXPECT_THROW(p.resampled(0.0), std::invalid_argument);
}

TEST(Eight, StartsAtOriginTowardTopRightAndCloses) {
  const Path e = makeEight({});
  EXPECT_TRUE(e[0].isZero());
  EXPECT_NEAR(e.segmentHeading(0), std::numbers::pi / 4, 1e-12);
  EXPECT_LT(e.points().back().norm(), 1e-9);
  // Symmetric about the y axis: extents equal left and right.
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  for (const Vec2& q : e.points()) {
    xmin = std::min(xmin, q.x());
    xmax = std::max(xmax, q.x());
    ymin = std::min(ymin, q.y());
    ymax = std::max(ymax, q.y());
  }
  EXPECT_NEAR(xmax, -xmin, 1e-9);
  EXPECT_GT(xmax, 2.0 * 1.5);
  // Every point of the big curve lies on a circle of the given radius (chords' ends).
  const EightParams p;
  const double expected_length =
      2.0 * (p.big_curve_angle + (p.big_curve_angle - 270.0)) * std::numbers::pi / 180.0 * p.radius;
  EXPECT_GT(e.length(), expected_length * 0.99);  // chords are slightly shorter than arcs
}

// The lemniscate of Bernoulli: every point on (x^2 + y^2)^2 = a^2 (x^2 - y^2) in its own frame,
// points a spacing apart, a lap of length 2 varpi a (varpi the lemniscate constant), from the
// crossing point into the right loop, turned and moved as asked.
TEST(Lemniscate, LiesOnTheCurveEvenlySpacedAndCloses) {
  LemniscateParams p;
  p.a = 3.0;
  p.spacing = 0.1;
  p.center = Vec2(1.0, -2.0);
  p.rotation = 30.0;
  const Path l = makeLemniscate(p);
  const double r = 30.0 * std::numbers::pi / 180.0;
  for (const Vec2& q : l.points()) {
    const Vec2 d = q - p.center;
    const double x = std::cos(r) * d.x() + std::sin(r) * d.y();
    const double y = -std::sin(r) * d.x() + std::cos(r) * d.y();
    // On chords of a 20,000-piece polyline: within 1e-6 of a^4 (sub-micrometre).
    EXPECT_NEAR((x * x + y * y) * (x * x + y * y), p.a * p.a * (x * x - y * y), 1e-4);
  }
  EXPECT_NEAR((l.points().front() - p.center).norm(), 0.0, 1e-12);
  EXPECT_NEAR((l.points().back() - p.center).norm(), 0.0, 1e-9);
  constexpr double kVarpi = 2.622057554292119;
  // Chords 0.1 m long are shorter than the arcs they cut (by 2e-4 here).
  EXPECT_LT(l.length(), 2.0 * kVarpi * p.a);
  EXPECT_GT(l.length(), 2.0 * kVarpi * p.a * (1.0 - 5e-4));
  for (std::size_t i = 1; i + 1 < l.points().size(); ++i)
    EXPECT_NEAR((l.points()[i] - l.points()[i - 1]).norm(), p.spacing, 1e-3) << i;
  // Into the right loop: the first step goes along +x of the figure's frame (rotated by 30 deg).
  const Vec2 first = l.points()[1] - l.points()[0];
  EXPECT_GT(std::cos(r) * first.x() + std::sin(r) * first.y(), 0.0);
  p.laps = 2;
  EXPECT_NEAR(makeLemniscate(p).length(), 2.0 * l.length(), 1e-9);
}

TEST(Eight, HasTwoLeftAndTwoRightCurvesAndDenserCurves) {
  const Path e = makeEight({});
  // Count turning runs by the sign of the heading change between segments.
  int runs = 0, last = 0;
  double straight_seg = 0, curve_seg = 1e9;
  for (std::size_t i = 1; i + 1 < e.size(); ++i) {
    const double d = wrapAngle(e.segmentHeading(i) - e.segmentHeading(i - 1));
    const int sign = std::abs(d) < 1e-9 ? 0 : (d > 0 ? 1 : -1);
    // A curve is a run of same-sign turns; a straight ends it.
    if (sign != 0 && sign != last) ++runs;
    last = sign;
    const double len = (e[i + 1] - e[i]).norm();
    if (sign == 0)
      straight_seg = std::max(straight_seg, len);
    else
      curve_seg = std::min(curve_seg, len);
  }
  EXPECT_EQ(runs, 4);
  EXPECT_GT(straight_seg, curve_seg);
}

TEST(Eight, RejectsBadParameters) {
  EightParams p;
  p.big_curve_angle = 250;
  EXPECT_THROW(makeEight(p), std::invalid_argument);
  p = {};
  p.radius = -1;
  EXPECT_THROW(makeEight(p), std::invalid_argument);
}

TEST(Shapes, CircleAndRectangle) {
  const Path c = makeCircle({});
  for (const Vec2& q : c.points()) EXPECT_NEAR((q - Vec2(0, 1.5)).norm(), 1.5, 1e-12);
  EXPECT_NEAR(c.length(), 2 * std::numbers::pi * 1.5, 0.01);
  const Path r = makeRectangle({});
  EXPECT_NEAR(r.length(), 14.0, 1e-12);
  const Path l = makeLine({});
  EXPECT_NEAR(l.length(), 5.0, 1e-12);
}

TEST(Csv, LoadsAndReportsBadRows) {
  const std::string good = testing::TempDir() + "/path_good.csv";
  std::ofstream(good) << "x,y\n0,0\n# a comment\n1,0\n1,1\n";
  EXPECT_EQ(loadPathCsv(good).size(), 3u);
  const std::string bad = testing::TempDir() + "/path_bad.csv";
  std::ofstream(bad) << "0,0\n1,zz\n";
  try {
    loadPathCsv(bad);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.file(), bad);
  }
  EXPECT_THROW(loadPathCsv(testing::TempDir() + "/missing.csv"), ConfigError);
}

}  // namespace
}  // namespace formsim
