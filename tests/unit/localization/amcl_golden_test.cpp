// Golden hashes of AMCL drives: every particle (pose and weight), the estimate, its covariance
// and the recovery averages after every filter update, for each laser model and combination.
// They pin the floating-point results bit for bit, so that a speed-up which reorders a sum or
// swaps a formula for an "equivalent" one shows here. If a change must move them, say why in
// the commit and paste the printed values.
#include <gtest/gtest.h>

#include <bit>
#include <cstdio>

#include "core/hash.hpp"
#include "localization/amcl.hpp"
#include "maps/ros_map.hpp"
#include "sensors/laser.hpp"

namespace formsim {
namespace {

const OccupancyMap& labMap() {
  static const OccupancyMap m =
      loadRosMap(std::string(FORMSIM_SOURCE_DIR) + "/scenarios/maps/lab.yaml");
  return m;
}

// The lab map with its origin turned and shifted: the world -> map transform is not a pure
// translation, which the sensor model handles on a path of its own.
const OccupancyMap& turnedLabMap() {
  static const OccupancyMap m = [] {
    OccupancyMap t = labMap();
    t.origin = {-6.0, -5.5, 0.3};
    return t;
  }();
  return m;
}

std::uint64_t hashDoubles(std::uint64_t h, std::initializer_list<double> values) {
  for (const double v : values) h = fnv1a(&v, sizeof v, h);
  return h;
}

std::uint64_t hashState(std::uint64_t h, const AmclLocalizer& amcl) {
  for (const Particle& p : amcl.filter().particles()) {
    h = hashDoubles(h, {p.pose.x, p.pose.y, p.pose.theta, p.weight});
  }
  const Pose2& e = amcl.filterPose();
  const Eigen::Matrix3d c = amcl.covariance();
  h = hashDoubles(h, {e.x, e.y, e.theta, amcl.filter().wSlow(), amcl.filter().wFast()});
  for (int i = 0; i < 9; ++i) h = hashDoubles(h, {c(i / 3, i % 3)});
  return hashDoubles(h, {static_cast<double>(amcl.particleCount())});
}

struct Drive {
  Pose2 start{0.0, 0.0, 0.785};
  Eigen::Vector3d cov{0.01, 0.01, 0.005};
  bool global = false;
  double metres = 3.0;
};

// Drives a circle of radius 1.2 m from `start` at 5 cm steps with slightly wrong odometry and a
// noisy laser; hashes the filter after every update.
std::uint64_t driveHash(const AmclParams& p, const OccupancyMap& map, const Drive& d,
                        std::uint64_t* updates) {
  AmclLocalizer amcl(p, map, 7);
  if (d.global) {
    amcl.initializeGlobal();
  } else {
    amcl.initialize(d.start, d.cov.asDiagonal());
  }
  LaserParams lp;
  lp.noise_sigma = 0.01;
  lp.dropout_prob = 0.02;
  lp.short_prob = 0.01;
  LaserScanner laser(lp, map, 8);
  LaserScan scan;
  std::uint64_t h = hashState(kFnv1aOffset, amcl);
  Pose2 truth = d.start, odom{0.0, 0.0, 0.0};
  const double step = 0.05, turn = step / 1.2;
  for (double s = 0.0; s <= d.metres; s += step) {
    laser.scan(truth, {}, scan);
    if (amcl.update(odom, &scan, laser.params().mount)) h = hashState(h, amcl);
    truth = composePose(truth, {step, 0.0, turn});
    odom = composePose(odom, {step * 1.01, 0.0, turn * 0.98});
  }
  *updates = amcl.updates();
  return h;
}

struct Case {
  const char* name;
  AmclParams params;
  const OccupancyMap* map;
  Drive drive;
  std::uint64_t hash;
};

AmclParams robotConfig() {
  AmclParams p;
  p.max_beams = 50;
  p.update_min_d = 0.1;
  p.update_min_a = 0.08;
  p.z_hit = 0.98;
  p.z_rand = 0.02;
  p.alpha1 = p.alpha2 = p.alpha3 = p.alpha4 = 0.05;
  p.min_particles = 300;
  p.max_particles = 1000;
  return p;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  // The scenarios' configuration: product of likelihood-field beams, KLD between 300 and 1000.
  out.push_back({"product", robotConfig(), &labMap(), {}, 0});
  // A wide initial belief near a wall, on the turned map: beams end off the grid.
  Drive wide;
  wide.start = {-5.5, -2.0, 3.0};
  wide.cov = {0.5, 0.5, 0.3};
  wide.metres = 1.5;
  out.push_back({"product_turned_map_wide", robotConfig(), &turnedLabMap(), wide, 0});
  // nav2's cube sum with its defaults.
  AmclParams cube;
  cube.laser_beam_combination = "nav2_cube_sum";
  cube.min_particles = 200;
  cube.max_particles = 800;
  out.push_back({"nav2_cube_sum", cube, &labMap(), {}, 0});
  out.push_back({"nav2_cube_sum_turned_map_wide", cube, &turnedLabMap(), wide, 0});
  // The beam model, product and cube sum.
  AmclParams beam = robotConfig();
  beam.laser_model_type = "beam";
  beam.min_particles = 100;
  beam.max_particles = 300;
  beam.max_beams = 30;
  out.push_back({"beam_product", beam, &labMap(), {}, 0});
  beam.laser_beam_combination = "nav2_cube_sum";
  out.push_back({"beam_cube_sum", beam, &turnedLabMap(), {}, 0});
  // Global localisation with recovery: uniform injection during resampling.
  AmclParams rec = robotConfig();
  rec.recovery_alpha_slow = 0.001;
  rec.recovery_alpha_fast = 0.1;
  rec.max_particles = 2000;
  Drive global;
  global.global = true;
  global.metres = 2.0;
  out.push_back({"global_recovery", rec, &labMap(), global, 0});
  // Golden values, from the reference implementation.
  const std::uint64_t golden[] = {
      0xa564bb816334950fULL, 0x7f9ab772a7fda2b4ULL, 0x44e69dfde7c0df5eULL, 0x864038027e501d9aULL,
      0x0663c3fffa1b6790ULL, 0x8bcabb97b6697cacULL, 0x0b9371bb152ac6e2ULL};
  for (std::size_t i = 0; i < out.size(); ++i) out[i].hash = golden[i];
  return out;
}

TEST(AmclGolden, EveryParticleBitForBit) {
  for (const Case& c : cases()) {
    std::uint64_t updates = 0;
    const std::uint64_t h = driveHash(c.params, *c.map, c.drive, &updates);
    std::printf("%-30s %3llu updates  hash 0x%016llxULL\n", c.name,
                static_cast<unsigned long long>(updates), static_cast<unsigned long long>(h));
    EXPECT_GT(updates, 5u) << c.name;
    EXPECT_EQ(h, c.hash) << c.name << ": actual 0x" << std::hex << h;
  }
}

// The batched likelihood (SIMD lanes, blocks of poses) gives the bits of the one-pose path for
// every pose, on and off the grid, for any particle count (a block and a tail).
TEST(AmclGolden, BatchedLikelihoodsEqualOnePoseAtATime) {
  LaserScanner laser(LaserParams{}, turnedLabMap(), 3);
  const LaserScan scan = laser.scan({-2.0, 0.5, 0.4});
  RandomStream rng(11);
  std::vector<Particle> particles(37);
  for (Particle& p : particles) {
    // Anywhere from well inside the room to several metres off the map.
    p.pose = {rng.uniform(-12.0, 12.0), rng.uniform(-9.0, 9.0), rng.uniform(-4.0, 4.0)};
  }
  particles[3].pose = {0.0, 0.0, 0.0};
  particles[5].pose = {-6.0, -5.5, -0.3};  // the map's origin, heading along its x axis
  for (const char* combination : {"product", "nav2_cube_sum"}) {
    LaserModelParams mp;
    mp.max_beams = 60;
    mp.product = std::string(combination) == "product";
    LaserSensorModel model(turnedLabMap(), mp);
    model.setScan(scan, laser.params().mount);
    std::vector<double> out(particles.size());
    model.logLikelihoods(particles, out);
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double one = model.logLikelihood(particles[i].pose);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(out[i]), std::bit_cast<std::uint64_t>(one))
          << combination << " particle " << i << ": " << out[i] << " vs " << one;
    }
  }
}

// A model keeps its beams' directions from scan to scan while the scan geometry stays: scans of
// changing geometry on one model give the bits of a fresh model for each scan, a turned mount
// included.
TEST(AmclGolden, AModelReusedAcrossScanGeometriesGivesAFreshModelsBits) {
  LaserParams wide, narrow;
  narrow.beams = 181;
  narrow.fov = 3.1;
  LaserScanner a(wide, labMap(), 3), b(narrow, labMap(), 4);
  RandomStream rng(5);
  std::vector<Particle> particles(40);
  for (Particle& p : particles)
    p.pose = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-3.0, 3.0)};
  LaserModelParams mp;
  mp.max_beams = 60;
  LaserSensorModel reused(labMap(), mp);
  int k = 0;
  for (LaserScanner* laser : {&a, &a, &b, &a, &b, &b}) {
    const Pose2 mount{0.2, 0.05, 0.1 * k};
    const LaserScan scan = laser->scan({0.1 * k, -0.2, 0.3 * k});
    LaserSensorModel fresh(labMap(), mp);
    reused.setScan(scan, mount);
    fresh.setScan(scan, mount);
    std::vector<double> got(particles.size()), want(particles.size());
    reused.logLikelihoods(particles, got);
    fresh.logLikelihoods(particles, want);
    for (std::size_t i = 0; i < particles.size(); ++i)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(got[i]), std::bit_cast<std::uint64_t>(want[i]))
          << "scan " << k << " particle " << i;
    ++k;
  }
}

}  // namespace
}  // namespace formsim
