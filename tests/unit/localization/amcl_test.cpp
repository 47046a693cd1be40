// AMCL end to end on synthetic drives: tracking, global localisation, kidnapping, a real map.
// Truth is a parametric path; odometry integrates the true steps with scale and heading errors;
// scans come from the LaserScanner at the true pose.
#include "localization/amcl.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "maps/likelihood_field.hpp"
#include "maps/ros_map.hpp"
#include "sensors/laser.hpp"

namespace formsim {
namespace {

const std::string kSrc = FORMSIM_SOURCE_DIR;

// Figure-eight through the origin, first towards the top-right, x in [-4.5, 4.5] and y in
// [-2, 2] m, sampled every ~5 cm (0.5 m/s at 10 Hz); `laps` times round.
std::vector<Pose2> eightPath(double laps, double cx = 0.0, double cy = 0.0) {
  std::vector<Pose2> out;
  for (double s = 0.0; s < laps * 2.0 * std::numbers::pi;) {
    const double dx = 4.5 * std::cos(s), dy = 4.0 * std::cos(2.0 * s);
    out.push_back({cx + 4.5 * std::sin(s), cy + 2.0 * std::sin(2.0 * s), std::atan2(dy, dx)});
    s += 0.05 / std::hypot(dx, dy);
  }
  return out;
}

// Odometry of a drive: the true relative steps with a 2 % scale error, 3 % random
// translation noise and a heading drift of 0.02 rad/m, composed from `start`.
std::vector<Pose2> odometryOf(const std::vector<Pose2>& truth, std::uint64_t seed) {
  RandomStream rng(seed);
  std::vector<Pose2> odom{truth.front()};
  for (std::size_t k = 1; k < truth.size(); ++k) {
    Pose2 d = relativePose(truth[k - 1], truth[k]);
    const double len = std::hypot(d.x, d.y);
    const double f = 1.02 + 0.03 * rng.normal();
    d = {d.x * f, d.y * f, d.theta + 0.02 * len + 0.05 * std::abs(d.theta) * rng.normal()};
    odom.push_back(composePose(odom.back(), d));
  }
  return odom;
}

struct DriveResult {
  std::vector<double> error;  // position error of pose(odom) at every step, m
  std::vector<double> heading_error;
  std::vector<int> updates_at;  // filter updates done by each step
};

// `after_step`, when given, is called after each step (to sample the filter's internals).
DriveResult drive(AmclLocalizer& amcl, LaserScanner& laser, const std::vector<Pose2>& truth,
                  const std::vector<Pose2>& odom,
                  const std::function<void()>& after_step = nullptr) {
  DriveResult r;
  LaserScan scan;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    laser.scan(truth[k], {}, scan);
    amcl.update(odom[k], &scan, laser.params().mount);
    const Pose2 est = amcl.pose(odom[k]);
    r.error.push_back(std::hypot(est.x - truth[k].x, est.y - truth[k].y));
    r.heading_error.push_back(std::abs(wrapAngle(est.theta - truth[k].theta)));
    r.updates_at.push_back(static_cast<int>(amcl.updates()));
    if (after_step) after_step();
  }
  return r;
}

// First filter update count from which the error stays below `tol` for the rest of the drive.
int convergedAfter(const DriveResult& r, double tol) {
  int from = -1;
  for (std::size_t k = 0; k < r.error.size(); ++k) {
    if (r.error[k] > tol || r.heading_error[k] > 0.1) {
      from = -1;
    } else if (from < 0) {
      from = r.updates_at[k];
    }
  }
  return from;
}

struct Stats {
  double max = 0.0, mean = 0.0;
};
Stats statsAfter(const DriveResult& r, int after_updates) {
  Stats s;
  int n = 0;
  for (std::size_t k = 0; k < r.error.size(); ++k) {
    if (r.updates_at[k] < after_updates) continue;
    s.max = std::max(s.max, r.error[k]);
    s.mean += r.error[k];
    ++n;
  }
  if (n) s.mean /= n;
  return s;
}

LaserParams noisyLaser() {
  LaserParams p;
  p.noise_sigma = 0.01;
  p.dropout_prob = 0.01;
  p.short_prob = 0.01;
  return p;
}

// The real robots' AMCL setup (JMUWRobotics volksbot amcl_diff_cfg.yaml: likelihood field,
// 50 beams, update_min_d 0.1 m, update_min_a 0.08 rad, z_hit 0.98, z_rand 0.02, sigma_hit 0.2)
// with the odometry alphas as variance coefficients of the corrected model: 0.05 each, i.e. a
// 22 % translation std, well above the synthetic odometry's 3 %.
AmclParams robotConfig() {
  AmclParams p;
  p.max_beams = 50;
  p.update_min_d = 0.1;
  p.update_min_a = 0.08;
  p.z_hit = 0.98;
  p.z_rand = 0.02;
  p.alpha1 = p.alpha2 = p.alpha3 = p.alpha4 = 0.05;
  return p;
}

const OccupancyMap& labMap() {
  static const OccupancyMap m = loadRosMap(kSrc + "/scenarios/maps/lab.yaml");
  return m;
}

TEST(Amcl, TracksTheEightInTheLabWithin10cm) {
  const OccupancyMap& map = labMap();
  const auto truth = eightPath(1.0);
  const auto odom = odometryOf(truth, 1);
  AmclLocalizer amcl(robotConfig(), map, 11);
  amcl.initialize({truth[0].x + 0.15, truth[0].y - 0.1, truth[0].theta + 0.05},
                  Eigen::Vector3d(0.25 * 0.25, 0.25 * 0.25, 0.1 * 0.1).asDiagonal());
  LaserScanner laser(noisyLaser(), map, 12);
  const DriveResult r = drive(amcl, laser, truth, odom);
  const Stats s = statsAfter(r, 5);
  std::printf(
      "tracking: %d updates, %zu particles at the end, error after 5 updates: max %.3f "
      "m, mean %.3f m\n",
      r.updates_at.back(), amcl.particleCount(), s.max, s.mean);
  EXPECT_LE(s.max, 0.10);
  EXPECT_LE(s.mean, 0.05);
  // Odometry alone ends farther off than the filter ever was (its random-walk drift is
  // seed-dependent; the lap-by-lap growth is checked in tests/integration).
  EXPECT_GT(std::hypot(odom.back().x - truth.back().x, odom.back().y - truth.back().y),
            1.5 * s.max);
  // Converged belief: few particles, small covariance.
  EXPECT_LE(amcl.particleCount(), 1000u);
  EXPECT_LT(amcl.covariance()(0, 0), 0.01);
}

TEST(Amcl, Nav2DefaultsTrackLooser) {
  // nav2's defaults update only every 0.25 m with alpha 0.2 (an 11 cm translation std per
  // update) and weigh beams with z_hit = z_rand = 0.5: a much flatter likelihood.
  const OccupancyMap& map = labMap();
  const auto truth = eightPath(1.0);
  const auto odom = odometryOf(truth, 1);
  AmclLocalizer amcl(AmclParams{}, map, 11);
  amcl.initialize(truth[0], Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  LaserScanner laser(noisyLaser(), map, 12);
  const DriveResult r = drive(amcl, laser, truth, odom);
  const Stats s = statsAfter(r, 5);
  std::printf("nav2 defaults: max %.3f m, mean %.3f m\n", s.max, s.mean);
  EXPECT_LE(s.max, 0.30);
  EXPECT_LE(s.mean, 0.15);
}

TEST(Amcl, GlobalLocalisationInTheLab) {
  const OccupancyMap& map = labMap();
  const auto truth = eightPath(1.5);
  const auto odom = odometryOf(truth, 2);
  AmclParams p = robotConfig();
  AmclLocalizer amcl(p, map, 21);
  amcl.initializeGlobal();
  EXPECT_EQ(amcl.particleCount(), 2000u);
  LaserScanner laser(noisyLaser(), map, 22);
  const DriveResult r = drive(amcl, laser, truth, odom);
  const int conv = convergedAfter(r, 0.10);
  std::printf(
      "global localisation: converged (error <= 0.10 m for good) after %d of %d "
      "updates\n",
      conv, r.updates_at.back());
  ASSERT_GE(conv, 0);
  EXPECT_LE(conv, 50);
}

// Augmented MCL: a 2 m teleport the odometry does not see. The robot drives one lap of the
// Eight, is carried 2 m to the left at the origin crossing and drives the Eight's right lobe
// shifted by (-2, 0) m (x in [-2, 2.5] m, clear of the walls). Claim: w_fast drops clearly
// below w_slow within a few updates, and the error is below 0.10 m (heading below 0.1 rad) for
// good within 60 filter updates (20 s at 0.5 m/s) after the teleport. Over seeds 31..50 the
// recovery took 8..53 updates (median 22); this seed takes 24 (6.7 s).
TEST(Amcl, RecoversFromKidnapping) {
  const OccupancyMap& map = labMap();
  const auto path = eightPath(1.5);
  const std::size_t kidnap = eightPath(1.0).size();  // back at the origin, heading top-right
  std::vector<Pose2> truth = path;
  for (std::size_t k = kidnap; k < truth.size(); ++k) {
    truth[k] = composePose(Pose2{-2.0, 0.0, 0.0}, path[k]);
  }
  const auto odom = odometryOf(path, 3);  // the odometry of the undisturbed drive
  AmclParams p = robotConfig();
  p.recovery_alpha_slow = 0.001;
  p.recovery_alpha_fast = 0.1;
  AmclLocalizer amcl(p, map, 31);
  amcl.initialize(truth[0], Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  LaserScanner laser(noisyLaser(), map, 32);
  std::vector<double> w_diff;  // recovery probability after each step
  const DriveResult r = drive(amcl, laser, truth, odom,
                              [&] { w_diff.push_back(amcl.filter().recoveryProbability()); });
  const int at_kidnap = r.updates_at[kidnap];
  // Tracking before the teleport.
  double max_before = 0.0;
  for (std::size_t k = 20; k < kidnap; ++k) max_before = std::max(max_before, r.error[k]);
  EXPECT_LE(max_before, 0.10);
  EXPECT_GT(r.error[kidnap], 1.9);
  // w_fast falls clearly below w_slow: within 5 updates at least a sixth of the particles are
  // injected at random (while tracking 1 - w_fast/w_slow stays at or below 0.10; the exact
  // value depends on the laser's noise draws).
  double w_diff_soon = 0.0;
  for (std::size_t k = kidnap; k < truth.size() && r.updates_at[k] <= at_kidnap + 5; ++k) {
    w_diff_soon = std::max(w_diff_soon, w_diff[k]);
  }
  EXPECT_GE(w_diff_soon, 0.15);
  const int conv = convergedAfter(r, 0.10);
  std::size_t conv_step = truth.size();
  for (std::size_t k = kidnap; k < truth.size(); ++k) {
    if (r.updates_at[k] == conv) {
      conv_step = k;
      break;
    }
  }
  std::printf(
      "kidnapping at update %d: w_diff %.2f within 5 updates, recovered after %d more updates "
      "(%.1f s), %d updates left in the drive, %zu particles at the end\n",
      at_kidnap, w_diff_soon, conv - at_kidnap, 0.1 * static_cast<double>(conv_step - kidnap),
      r.updates_at.back() - conv, amcl.particleCount());
  ASSERT_GE(conv, at_kidnap);
  EXPECT_LE(conv - at_kidnap, 60);
  EXPECT_LE(0.1 * static_cast<double>(conv_step - kidnap), 20.0);
  // ... and stays recovered for a while (the rest of the lobe).
  EXPECT_GE(r.updates_at.back() - conv, 40);
}

TEST(Amcl, TracksInTheDepotMap) {
  const OccupancyMap map = loadRosMap(kSrc + "/tests/data/maps/depot.yaml");
  // Find a 6 m straight line with >= 0.6 m of free clearance along it (independently of AMCL:
  // from the distance field and the free cells).
  const LikelihoodField clear(map, 5.0);
  const int need = static_cast<int>(6.0 / map.resolution);
  Pose2 start;
  bool found = false;
  for (int y = map.height / 2; y < map.height && !found; ++y) {
    int run = 0;
    for (int x = 0; x < map.width && !found; ++x) {
      run = (map.free(x, y) && clear.cellDistance(x, y) >= 0.6) ? run + 1 : 0;
      if (run == need) {
        const Vec2 a = map.cellCenter(x - need + 1, y);
        start = {a.x(), a.y(), 0.0};
        found = true;
      }
    }
  }
  ASSERT_TRUE(found);
  // There and back: 6 m east, turn in place, 6 m west.
  std::vector<Pose2> truth;
  for (double s = 0.0; s <= 6.0; s += 0.05) truth.push_back({start.x + s, start.y, 0.0});
  for (double a = 0.0; a <= std::numbers::pi; a += 0.1)
    truth.push_back({start.x + 6.0, start.y, a});
  for (double s = 6.0; s >= 0.0; s -= 0.05)
    truth.push_back({start.x + s, start.y, std::numbers::pi});
  const auto odom = odometryOf(truth, 4);
  AmclLocalizer amcl(robotConfig(), map, 41);
  amcl.initialize({start.x + 0.1, start.y + 0.1, 0.03},
                  Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal());
  LaserScanner laser(noisyLaser(), map, 42);
  const DriveResult r = drive(amcl, laser, truth, odom);
  const Stats s = statsAfter(r, 3);
  std::printf("depot from (%.2f, %.2f): %d updates, max error %.3f m, mean %.3f m\n", start.x,
              start.y, r.updates_at.back(), s.max, s.mean);
  EXPECT_LE(s.max, 0.10);
}

TEST(Amcl, UpdatesOnlyAfterEnoughMotionAndIsDeterministic) {
  const OccupancyMap& map = labMap();
  const auto truth = eightPath(0.3);
  const auto odom = odometryOf(truth, 5);
  AmclParams p;
  AmclLocalizer a(p, map, 51), b(p, map, 51);
  for (AmclLocalizer* l : {&a, &b}) l->initialize(truth[0], Eigen::Matrix3d::Identity() * 0.01);
  LaserScanner la(noisyLaser(), map, 52), lb(noisyLaser(), map, 52);
  AmclLocalizer* ls[2] = {&a, &b};
  LaserScanner* ss[2] = {&la, &lb};
  LaserScan s;
  // The first scan after initialisation always updates; then only after > 0.25 m along x or y
  // or > 0.2 rad; without a scan never.
  for (int i = 0; i < 2; ++i) {
    EXPECT_FALSE(ls[i]->update(odom[0], nullptr, la.params().mount));
    ss[i]->scan(truth[0], {}, s);
    EXPECT_TRUE(ls[i]->update(odom[0], &s, la.params().mount));
  }
  Pose2 last = odom[0];
  for (std::size_t k = 1; k < truth.size(); ++k) {
    bool updated[2];
    for (int i = 0; i < 2; ++i) {
      ss[i]->scan(truth[k], {}, s);
      updated[i] = ls[i]->update(odom[k], &s, ss[i]->params().mount);
    }
    const bool expect = std::abs(odom[k].x - last.x) > 0.25 ||
                        std::abs(odom[k].y - last.y) > 0.25 ||
                        std::abs(wrapAngle(odom[k].theta - last.theta)) > 0.2;
    ASSERT_EQ(updated[0], expect) << k;
    ASSERT_EQ(updated[1], expect);
    if (expect) last = odom[k];
    // Same seed, same calls: the same estimate, bit for bit.
    ASSERT_EQ(a.pose(odom[k]), b.pose(odom[k]));
  }
  EXPECT_GT(a.updates(), 3u);
  ASSERT_EQ(a.particleCount(), b.particleCount());
  for (std::size_t i = 0; i < a.particleCount(); ++i) {
    ASSERT_EQ(a.filter().particles()[i].pose, b.filter().particles()[i].pose);
  }
  // pose() composes the odometry since the last update onto the filter estimate.
  const Pose2 moved = composePose(odom.back(), {0.3, 0.1, 0.2});
  const Pose2 expect = composePose(a.filterPose(), relativePose(last, moved));
  EXPECT_NEAR(a.pose(moved).x, expect.x, 1e-12);
  EXPECT_NEAR(a.pose(moved).theta, expect.theta, 1e-12);
}

TEST(Amcl, ParamsHaveNav2DefaultsAndValidate) {
  const ParamSet d = defaultParams(amclParamSpecs());
  const AmclParams a = readAmclParams(d);
  EXPECT_EQ(a.min_particles, 500);
  EXPECT_EQ(a.max_particles, 2000);
  EXPECT_DOUBLE_EQ(a.alpha1, 0.2);
  EXPECT_DOUBLE_EQ(a.pf_z, 0.99);
  EXPECT_DOUBLE_EQ(a.update_min_d, 0.25);
  EXPECT_EQ(a.laser_model_type, "likelihood_field");
  EXPECT_EQ(a.max_beams, 60);
  ParamSet bad = d;
  ParamValue v = bad.values().at("min_particles");
  v.number = 3000;
  bad.set("min_particles", v);
  try {
    readAmclParams(bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "min_particles");
  }
}

TEST(Amcl, BeamModelAlsoTracks) {
  const OccupancyMap& map = labMap();
  const auto truth = eightPath(0.5);
  const auto odom = odometryOf(truth, 6);
  AmclParams p;
  p.laser_model_type = "beam";
  p.max_particles = 800;
  p.min_particles = 200;
  p.max_beams = 30;
  AmclLocalizer amcl(p, map, 61);
  amcl.initialize(truth[0], Eigen::Vector3d(0.01, 0.01, 0.005).asDiagonal());
  LaserScanner laser(noisyLaser(), map, 62);
  const DriveResult r = drive(amcl, laser, truth, odom);
  const Stats s = statsAfter(r, 3);
  std::printf("beam model: max error %.3f m, mean %.3f m\n", s.max, s.mean);
  EXPECT_LE(s.max, 0.15);
}

// The position std is the worst direction's: a bound holds however the map is turned.
TEST(AmclConfidence, PositionStdIsTheLargestAxisOfTheEllipse) {
  PoseConfidence c;
  c.covariance.diagonal() << 0.04, 0.01, 0.0025;
  EXPECT_DOUBLE_EQ(c.positionStd(), 0.2);
  EXPECT_DOUBLE_EQ(c.headingStd(), 0.05);
  // The same ellipse turned by 30 degrees.
  const double a = 0.5235987755982988, ca = std::cos(a), sa = std::sin(a);
  Eigen::Matrix2d r;
  r << ca, -sa, sa, ca;
  c.covariance.topLeftCorner<2, 2>() = r * Eigen::Vector2d(0.04, 0.01).asDiagonal() * r.transpose();
  EXPECT_NEAR(c.positionStd(), 0.2, 1e-12);
}

// Each bound on its own fails an update; all of them together pass it.
TEST(AmclConfidence, EveryBoundOfTheRuleCounts) {
  AmclParams p;  // 0.9, 0.2 m, 0.1 rad
  PoseConfidence c;
  c.best_weight = 0.95;
  c.covariance.diagonal() << 0.01, 0.01, 0.005;
  EXPECT_TRUE(meetsLocalizedBounds(p, c));
  PoseConfidence light = c, wide = c, turned = c;
  light.best_weight = 0.85;
  wide.covariance(1, 1) = 0.05;  // 0.22 m along y
  turned.covariance(2, 2) = 0.0121;
  EXPECT_FALSE(meetsLocalizedBounds(p, light));
  EXPECT_FALSE(meetsLocalizedBounds(p, wide));
  EXPECT_FALSE(meetsLocalizedBounds(p, turned));
}

// In the localizer: not localized at initialisation, localized after localized_updates passing
// updates in a row, and an initialisation starts the count again.
TEST(AmclConfidence, LocalizedAfterTheConsecutiveUpdatesAndResetByAnInitialisation) {
  const OccupancyMap& map = labMap();
  AmclParams p = robotConfig();
  p.localized_updates = 4;
  AmclLocalizer amcl(p, map, 11);
  const Pose2 start{0.0, 0.0, 0.3};
  amcl.initialize(start, Eigen::Vector3d(0.0004, 0.0004, 0.0001).asDiagonal());
  EXPECT_FALSE(amcl.confidence().localized);
  LaserScanner laser(noisyLaser(), map, 5);
  LaserScan scan;
  std::uint64_t localized_at = 0;
  Pose2 truth = start;
  for (int k = 0; k < 12; ++k) {
    truth = composePose(truth, {0.15, 0.0, 0.05});
    laser.scan(truth, {}, scan);
    amcl.forceUpdate();
    ASSERT_TRUE(amcl.update(truth, &scan, laser.params().mount));
    const PoseConfidence& c = amcl.confidence();
    EXPECT_EQ(c.updates, static_cast<std::uint64_t>(k + 1));
    EXPECT_GE(c.clusters, 1u);
    EXPECT_EQ(c.recovery, 0.0);  // recovery off
    if (c.localized && localized_at == 0) localized_at = c.updates;
  }
  EXPECT_EQ(localized_at, 4u);
  amcl.initialize(start, Eigen::Vector3d(0.0004, 0.0004, 0.0001).asDiagonal());
  EXPECT_FALSE(amcl.confidence().localized);
}

}  // namespace
}  // namespace formsim
