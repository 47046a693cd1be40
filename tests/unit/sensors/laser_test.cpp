// The simulated laser: analytic ranges in a square room, robot footprints, noise and failure
// statistics, determinism.
#include "sensors/laser.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <vector>

namespace formsim {
namespace {

// A room whose inner faces are exactly x, y = +-2 m: 0.05 m cells, origin (-3, -3), cells with
// index < 20 or >= 100 are wall.
OccupancyMap squareRoom() {
  OccupancyMap m;
  m.resolution = 0.05;
  m.origin = {-3.0, -3.0, 0.0};
  m.width = m.height = 120;
  m.cells.assign(120 * 120, 0);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 120; ++x)
      if (x < 20 || x >= 100 || y < 20 || y >= 100) m.cells[m.index(x, y)] = 100;
  return m;
}

// Distance from p along heading a to the inside of the square [-2, 2]^2.
double squareDistance(const Vec2& p, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = std::numeric_limits<double>::infinity();
  if (dx > 1e-12) t = std::min(t, (2.0 - p.x()) / dx);
  if (dx < -1e-12) t = std::min(t, (-2.0 - p.x()) / dx);
  if (dy > 1e-12) t = std::min(t, (2.0 - p.y()) / dy);
  if (dy < -1e-12) t = std::min(t, (-2.0 - p.y()) / dy);
  return t;
}

TEST(Laser, SeesAnalyticWallDistancesOnEveryBeam) {
  const OccupancyMap room = squareRoom();
  LaserParams p;  // 271 beams, 270 degrees, mount 0.2 m forward
  LaserScanner laser(p, room, 1);
  for (const Pose2 robot : {Pose2{0.3, -0.2, 0.4}, Pose2{-1.1, 1.3, -2.5}, Pose2{1.5, 1.5, 3.0}}) {
    const LaserScan s = laser.scan(robot);
    ASSERT_EQ(s.ranges.size(), 271u);
    EXPECT_NEAR(s.angle_min, -0.5 * 4.712389, 1e-12);
    EXPECT_NEAR(s.angle_increment, 4.712389 / 270.0, 1e-12);
    const Vec2 sensor = robot.position() + rotate({0.2, 0.0}, robot.theta);
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
      EXPECT_NEAR(s.ranges[i], squareDistance(sensor, robot.theta + s.angle(i)), 1e-9) << i;
    }
  }
}

TEST(Laser, SeesAnotherRobotsBox) {
  const OccupancyMap room = squareRoom();
  LaserParams p;
  p.mount = {0.0, 0.0, 0.0};
  LaserScanner laser(p, room, 1);
  const Pose2 robot{-1.0, 0.0, 0.0};
  // Beam 135 points straight ahead (angle 0).
  const Footprint axis{{0.0, 0.0, 0.0}, 0.4, 0.3};
  LaserScan s = laser.scan(robot, std::span<const Footprint>(&axis, 1));
  EXPECT_NEAR(s.angle(135), 0.0, 1e-12);
  EXPECT_NEAR(s.ranges[135], 1.0 - 0.2, 1e-12);
  // Rotated 45 degrees, a 0.4 m square shows its corner at 0.4 / sqrt(2) from its centre.
  const Footprint diamond{{0.0, 0.0, std::numbers::pi / 4}, 0.4, 0.4};
  s = laser.scan(robot, std::span<const Footprint>(&diamond, 1));
  EXPECT_NEAR(s.ranges[135], 1.0 - 0.4 / std::sqrt(2.0), 1e-12);
  // Beam 10 degrees left: the ray y = tan(10 deg)(x + 1) meets the box side x = -0.2 at
  // y = 0.141 < 0.15, so at distance 0.8 / cos(10 deg).
  EXPECT_NEAR(s.angle(145), 10.0 * std::numbers::pi / 180.0, 1e-6);
  s = laser.scan(robot, std::span<const Footprint>(&axis, 1));
  EXPECT_NEAR(s.ranges[145], 0.8 / std::cos(s.angle(145)), 1e-9);
  // Beams that miss the box see the wall.
  EXPECT_NEAR(s.ranges[0], squareDistance(robot.position(), s.angle(0)), 1e-9);
  // A box behind the wall is hidden by it; a box containing the sensor is not seen.
  const Footprint own{{-1.0, 0.0, 0.0}, 0.6, 0.5};
  s = laser.scan(robot, std::span<const Footprint>(&own, 1));
  EXPECT_NEAR(s.ranges[135], 3.0, 1e-9);
}

TEST(Laser, GaussianNoiseStatistics) {
  const OccupancyMap room = squareRoom();
  LaserParams p;
  p.noise_sigma = 0.02;
  LaserScanner laser(p, room, 42);
  const Pose2 robot{0.1, 0.2, 0.3};
  const Vec2 sensor = robot.position() + rotate({0.2, 0.0}, robot.theta);
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  LaserScan s;
  for (int k = 0; k < 200; ++k) {
    laser.scan(robot, {}, s);
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
      const double e = s.ranges[i] - squareDistance(sensor, robot.theta + s.angle(i));
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // n = 54,200: the mean is within 4 standard errors (4 * 0.02 / sqrt(n) = 3.4e-4) of 0, and
  // the sample std within 2 % of 0.02 (its standard error is 0.3 %).
  EXPECT_NEAR(mean, 0.0, 3.5e-4);
  EXPECT_NEAR(sd, 0.02, 0.0004);
}

TEST(Laser, DropoutAndShortReadingRates) {
  const OccupancyMap room = squareRoom();
  LaserParams p;
  p.dropout_prob = 0.1;
  p.short_prob = 0.2;
  LaserScanner laser(p, room, 7);
  const Pose2 robot{0.0, 0.0, 0.0};
  const Vec2 sensor{0.2, 0.0};
  std::size_t n = 0, drop = 0, shorter = 0;
  double short_frac_sum = 0.0;
  LaserScan s;
  for (int k = 0; k < 200; ++k) {
    laser.scan(robot, {}, s);
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
      const double truth = squareDistance(sensor, s.angle(i));
      ++n;
      if (s.ranges[i] == p.range_max) {
        ++drop;
      } else if (s.ranges[i] < truth - 1e-9) {
        ++shorter;
        short_frac_sum += (s.ranges[i] - p.range_min) / (truth - p.range_min);
      } else {
        EXPECT_NEAR(s.ranges[i], truth, 1e-9);
      }
    }
  }
  // Binomial tolerances: 5 standard deviations.
  const auto tol = [&](double q) { return 5.0 * std::sqrt(n * q * (1 - q)); };
  EXPECT_NEAR(static_cast<double>(drop), n * 0.1, tol(0.1));
  EXPECT_NEAR(static_cast<double>(shorter), n * 0.2, tol(0.2));
  // A short reading is uniform in [range_min, truth]: its mean relative position is 1/2.
  EXPECT_NEAR(short_frac_sum / shorter, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / shorter));
}

TEST(Laser, DeterministicForASeed) {
  const OccupancyMap room = squareRoom();
  LaserParams p;
  p.noise_sigma = 0.01;
  p.dropout_prob = 0.05;
  p.short_prob = 0.05;
  LaserScanner a(p, room, 99), b(p, room, 99), c(p, room, 100);
  const Pose2 robot{0.5, -0.5, 1.0};
  for (int k = 0; k < 5; ++k) {
    const LaserScan sa = a.scan(robot), sb = b.scan(robot), sc = c.scan(robot);
    EXPECT_EQ(sa.ranges, sb.ranges);
    EXPECT_NE(sa.ranges, sc.ranges);
  }
}

TEST(Laser, ParamsValidateAndNameTheKey) {
  ParamSet ok = defaultParams(laserParamSpecs());
  const LaserParams d = readLaserParams(ok);
  EXPECT_EQ(d.beams, 271);
  EXPECT_DOUBLE_EQ(d.range_max, 20.0);
  EXPECT_DOUBLE_EQ(d.mount.x, 0.2);
  ParamSet bad = ok;
  ParamValue v = bad.values().at("range_max");
  v.number = 0.01;  // below range_min 0.05
  bad.set("range_max", v);
  try {
    readLaserParams(bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "range_max");
  }
}

// Each beam of `scan` reads what testing it against every box reads (trueRange, which aims each
// beam with its own sin/cos, so within rounding). `hits` counts the beams a box shortened.
void expectEveryBeamAsTestingEveryBox(const LaserScanner& laser, const Pose2& sensor,
                                      const std::vector<Footprint>& boxes, const LaserScan& scan,
                                      int trial, int& hits) {
  const LaserParams& p = laser.params();
  for (int i = 0; i < p.beams; ++i) {
    const double angle = scan.angle(static_cast<std::size_t>(i));
    double want = laser.trueRange(sensor, angle, boxes);
    if (want < p.range_max) want = std::max(want, p.range_min);  // what the scan reports
    ASSERT_NEAR(scan.ranges[static_cast<std::size_t>(i)], want, 1e-9)
        << "trial " << trial << " beam " << i << " of " << boxes.size() << " boxes";
    hits += want < laser.trueRange(sensor, angle, {});
  }
}

// Each box is tested only with the beams its bounding circle spans: on random crowds, fields of
// view up to a full ring and sensors inside a circle, every beam still sees what testing it
// against every box sees (trueRange, which aims each beam with its own sin/cos, so within
// rounding).
TEST(Laser, EveryBeamSeesWhatTestingEveryBoxSees) {
  const OccupancyMap room = squareRoom();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-1.9, 1.9), ang(-3.2, 3.2), size(0.05, 0.8);
  int hits = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    LaserParams p;
    const double fovs[] = {0.5, 4.712389, 6.0, 2 * std::numbers::pi * 23 / 24,
                           2 * std::numbers::pi};
    p.fov = fovs[trial % 5];
    p.beams = 2 + trial % 90;  // both sides of LaserScanner's 64-beam switch
    p.mount = {0.0, 0.0, 0.0};
    LaserScanner laser(p, room, 1);
    const Pose2 sensor{pos(rng), pos(rng), ang(rng)};
    std::vector<Footprint> boxes;
    for (int b = 0; b < 1 + trial % 12; ++b)
      boxes.push_back({{pos(rng), pos(rng), ang(rng)}, size(rng), size(rng)});
    if (trial % 7 == 0)  // the sensor within a box's bounding circle, outside the box
      boxes.push_back({{sensor.x + 0.3, sensor.y, 0.7}, 0.2, 0.5});
    const LaserScan scan = laser.scan(sensor, boxes);
    expectEveryBeamAsTestingEveryBox(laser, sensor, boxes, scan, trial, hits);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(hits, 4000);  // the boxes are seen, so a skipped one would show
}

// The slab test, written plainly: the bits rayFootprintDistance must give, whether it takes
// both slabs at once (SSE2) or one at a time (a ray parallel to a side).
double plainSlab(const Vec2& origin, const Vec2& dir, const Footprint& box) {
  const double inf = std::numeric_limits<double>::infinity();
  const double c = std::cos(box.pose.theta), s = std::sin(box.pose.theta);
  const double rx = origin.x() - box.pose.x, ry = origin.y() - box.pose.y;
  const double o[2] = {c * rx + s * ry, -s * rx + c * ry};
  const double half[2] = {0.5 * box.length, 0.5 * box.width};
  const double d[2] = {c * dir.x() + s * dir.y(), -s * dir.x() + c * dir.y()};
  double t0 = -inf, t1 = inf;
  for (int i = 0; i < 2; ++i) {
    if (d[i] == 0.0) {
      if (std::abs(o[i]) > half[i]) return inf;
      continue;
    }
    double a = (-half[i] - o[i]) / d[i], b = (half[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 > t1 || t0 < 0.0 ? inf : t0;
}

TEST(Laser, RayFootprintDistanceIsThePlainSlabTestsBits) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), ang(-3.2, 3.2), size(0.01, 1.5);
  int hits = 0;
  for (int k = 0; k < 200000; ++k) {
    const Vec2 origin{pos(rng), pos(rng)};
    // Every 8th ray along a side of an unrotated box: one slab's direction is exactly 0.
    const bool parallel = k % 8 == 0;
    const double a = ang(rng);
    const Vec2 unit = !parallel     ? Vec2{std::cos(a), std::sin(a)}
                      : k % 16 == 0 ? Vec2{1.0, 0.0}
                                    : Vec2{0.0, 1.0};
    const Footprint box{{pos(rng), pos(rng), parallel ? 0.0 : ang(rng)}, size(rng), size(rng)};
    const double got = rayFootprintDistance(origin, unit, box), want = plainSlab(origin, unit, box);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want)) << "ray " << k;
    hits += std::isfinite(want);
  }
  EXPECT_GT(hits, 10000);
}

// Where beams are closer together than coarseAtan2's error (1.15e-5 rad at its worst, near
// 0.377 rad), the beam nearest a box's bearing may be two beams from the guess: a box narrower
// than a beam apart, there, is still seen by the beam that crosses it. (With kTangentSlack at
// 1e-9 the beams that pass reach 4.5e-5 rad past the box's circle, which covers the error by
// itself; the scanner's window of beams is what keeps this true at any slack: at 1e-13 and a
// window of one beam either side, this test fails.)
TEST(Laser, ABoxNarrowerThanTheBearingErrorIsSeen) {
  const OccupancyMap room = squareRoom();
  LaserParams p;
  p.fov = 0.8;
  p.beams = 100000;  // 8e-6 rad apart
  p.mount = {0.0, 0.0, 0.0};
  LaserScanner laser(p, room, 1);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3), ang(-3.2, 3.2);
  int hits = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Pose2 sensor{0.1, -0.2, ang(rng)};
    const double bearing = (trial % 2 ? 0.377 : -0.377) + jitter(rng);
    const double a = sensor.theta + bearing;
    const std::vector<Footprint> box = {
        {{sensor.x + 0.5 * std::cos(a), sensor.y + 0.5 * std::sin(a), ang(rng)}, 2e-6, 2e-6}};
    const LaserScan scan = laser.scan(sensor, box);
    const int centre =
        static_cast<int>(std::lround((bearing + 0.5 * p.fov) / scan.angle_increment));
    for (int i = centre - 20; i <= centre + 20; ++i) {
      const auto b = static_cast<std::size_t>(i);
      const double want = laser.trueRange(sensor, scan.angle(b), box);
      ASSERT_NEAR(scan.ranges[b], want, 1e-9) << "trial " << trial << " beam " << i;
      hits += want < 1.0;
    }
  }
  EXPECT_GT(hits, 20);
}

}  // namespace
}  // namespace formsim

namespace formsim {
namespace {

// A masked scan (the beams AMCL reads, or any others) against the full scan of a laser with
// the same seed: the read beams are the same bits, with noise, dropouts, short readings and
// other robots in view. In the closed room every beam returns, so the unread ones are not cast
// and read NaN; where a beam may not return (a range shorter than the room, a door), all are.
// The simulation hands a scan the robots of a grid query: runs of bodies that hold the
// scanning robot's own and some beyond the laser's reach. The scan is the same bits as one
// given only the others within reach; with the sensor mounted outside its own body, which
// would otherwise be seen.
TEST(Laser, ARunOfBodiesWithItsOwnAndFarOnesScansAsTheOthersInReach) {
  const OccupancyMap room = squareRoom();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> pos(-0.3, 0.3), ang(-3.2, 3.2), far(1.4, 1.7),
      edge(1.2, 1.39), near(0.0, 1.3);
  int seen = 0, edge_hits = 0;
  for (int trial = 0; trial < 200; ++trial) {
    LaserParams p;
    p.beams = trial % 2 ? 24 : 271;  // both ways of finding a body's beams
    p.fov = trial % 2 ? 2 * std::numbers::pi * 23 / 24 : 4.712389;
    p.range_max = 1.0;          // the room (+-2 m) hides none of them
    p.mount = {0.5, 0.0, 0.0};  // ahead of its own 0.6 m x 0.5 m body
    const Pose2 robot{pos(rng), pos(rng), ang(rng)};
    std::vector<SeenBody> bodies, within;
    std::vector<Footprint> within_boxes;                // the same, for trueRange
    bodies.push_back(SeenBody::of({robot, 0.6, 0.5}));  // its own
    const std::size_t self = 0;
    const Vec2 sensor = robot.position() + rotate(p.mount.position(), robot.theta);
    for (int b = 0; b < 12; ++b) {
      // Some beyond reach (range_max + the half diagonal, 0.39 m), some at its edge.
      const double a = ang(rng);
      const double d = b % 3 == 0 ? far(rng) : b % 3 == 1 ? edge(rng) : near(rng);
      // An edge one turns a corner to the sensor: its nearest point is at d - 0.39 m.
      const double heading = b % 3 == 1 ? a + std::numbers::pi - std::atan2(0.25, 0.3) : ang(rng);
      const Footprint box{
          {sensor.x() + d * std::cos(a), sensor.y() + d * std::sin(a), heading}, 0.6, 0.5};
      const SeenBody body = SeenBody::of(box);
      bodies.push_back(body);
      if ((body.centre - sensor).norm() <= p.range_max + body.radius) {
        within.push_back(body);
        within_boxes.push_back(box);
      }
    }
    std::shuffle(bodies.begin() + 1, bodies.end(), rng);
    std::swap(bodies[self], bodies[static_cast<std::size_t>(trial) % bodies.size()]);
    const SeenBody* own = &bodies[static_cast<std::size_t>(trial) % bodies.size()];
    // Cut into runs, some empty.
    std::vector<std::span<const SeenBody>> runs;
    for (std::size_t at = 0; at < bodies.size();) {
      const std::size_t len = std::min(bodies.size() - at, static_cast<std::size_t>(rng() % 4));
      runs.emplace_back(bodies.data() + at, len);
      at += len;
    }
    LaserScanner a(p, room, 9), b(p, room, 9), c(p, room, 9), laser(p, room, 9);
    LaserScan sa, sb, sc;
    a.scanAmong(robot, {runs, own}, sa);
    b.scan(robot, within, sb);
    std::vector<SeenBody> with_own = within;
    with_own.push_back(*own);
    c.scan(robot, with_own, sc);
    const Pose2 sensor_pose{sensor.x(), sensor.y(), robot.theta};
    for (std::size_t i = 0; i < sa.ranges.size(); ++i) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(sa.ranges[i]),
                std::bit_cast<std::uint64_t>(sb.ranges[i]))
          << "trial " << trial << " beam " << i;
      // Neither dropped a body within reach: each beam as testing it against every box.
      double want = laser.trueRange(sensor_pose, sa.angle(i), within_boxes);
      if (want < p.range_max) want = std::max(want, p.range_min);  // what the scan reports
      ASSERT_NEAR(sa.ranges[i], want, 1e-9) << "trial " << trial << " beam " << i;
      edge_hits +=
          sa.ranges[i] > 0.9 && sa.ranges[i] < laser.trueRange(sensor_pose, sa.angle(i), {});
    }
    seen += sb.ranges != sc.ranges;  // its own body is in view
  }
  EXPECT_GT(seen, 60);
  EXPECT_GT(edge_hits, 100);  // boxes seen near the end of the range
}

// The scan takes the bodies in reach a chunk at a time (LaserScanner::kChunk): crowds of up to
// five chunks, each beam checked against every box.
TEST(Laser, ACrowdOfSeveralChunksIsSeenWhole) {
  const OccupancyMap room = squareRoom();
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> pos(-1.9, 1.9), ang(-3.2, 3.2), size(0.02, 0.1);
  int hits = 0;
  for (int trial = 0; trial < 120; ++trial) {
    LaserParams p;
    p.beams = trial % 3 == 0 ? 271 : trial % 3 == 1 ? 24 : 64;
    p.mount = {0.0, 0.0, 0.0};
    LaserScanner laser(p, room, 3);
    const Pose2 sensor{0.5 * pos(rng), 0.5 * pos(rng), ang(rng)};
    std::vector<Footprint> boxes;
    const int count = 60 + static_cast<int>(rng() % 260);
    for (int b = 0; b < count; ++b)
      boxes.push_back({{pos(rng), pos(rng), ang(rng)}, size(rng), size(rng)});
    const LaserScan scan = laser.scan(sensor, boxes);
    expectEveryBeamAsTestingEveryBox(laser, sensor, boxes, scan, trial, hits);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(hits, 10000);
}

TEST(Laser, AMaskedScanReadsTheFullScansBitsOnTheBeamsItReads) {
  OccupancyMap room = squareRoom();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> pos(-1.8, 1.8), ang(-3.2, 3.2);
  std::bernoulli_distribution coin(0.2);
  for (const bool door : {false, true}) {
    if (door)  // through the west wall, 20 cells thick
      for (int y = 50; y < 70; ++y)
        for (int x = 0; x < 20; ++x) room.cells[room.index(x, y)] = 0;
    const auto caster = std::make_shared<const GridRayCaster>(room);
    for (const double range_max : {20.0, 3.0}) {
      LaserParams p;
      p.noise_sigma = 0.02;
      p.dropout_prob = 0.05;
      p.short_prob = 0.05;
      p.range_max = range_max;
      const bool skips = !door && range_max == 20.0;
      for (int trial = 0; trial < 40; ++trial) {
        p.beams = trial % 2 ? 24 : 271;  // both ways of finding a body's beams
        std::vector<std::uint8_t> read(static_cast<std::size_t>(p.beams));
        for (auto& r : read) r = coin(rng);
        LaserScanner full(p, caster, 7), masked(p, caster, 7);
        std::vector<SeenBody> others;
        for (int b = 0; b < 3; ++b)
          others.push_back(SeenBody::of({{pos(rng), pos(rng), ang(rng)}, 0.6, 0.5}));
        LaserScan a, b;
        for (int k = 0; k < 3; ++k) {  // a few scans: the stream of scan k is its own
          const Pose2 robot{pos(rng), pos(rng), ang(rng)};
          full.scan(robot, others, a);
          masked.scan(robot, others, b, read);
          for (std::size_t i = 0; i < read.size(); ++i) {
            if (read[i] || !skips)
              ASSERT_EQ(std::bit_cast<std::uint64_t>(b.ranges[i]),
                        std::bit_cast<std::uint64_t>(a.ranges[i]))
                  << "door " << door << " range " << range_max << " trial " << trial << " beam "
                  << i;
            else
              ASSERT_TRUE(std::isnan(b.ranges[i])) << "beam " << i;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace formsim
