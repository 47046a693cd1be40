// Laser scan and AMCL update costs in the lab map.
#include <benchmark/benchmark.h>

#include "localization/amcl.hpp"
#include "maps/ros_map.hpp"
#include "sensors/laser.hpp"

namespace formsim {
namespace {

const OccupancyMap& lab() {
  static const OccupancyMap m =
      loadRosMap(std::string(FORMSIM_SOURCE_DIR) + "/scenarios/maps/lab.yaml");
  return m;
}

// 271 beams, 270 degrees, 20 m, noise on; the robot on the Eight with two other robots in view.
void BM_LaserScan271TwoRobots(benchmark::State& state) {
  LaserParams p;
  p.noise_sigma = 0.01;
  LaserScanner laser(p, lab(), 1);
  const SeenBody others[2] = {SeenBody::of({{1.5, 0.8, 0.3}, 0.6, 0.5}),
                              SeenBody::of({{-2.0, -1.0, -1.0}, 0.6, 0.5})};
  LaserScan scan;
  double theta = 0.0;
  for (auto _ : state) {
    theta += 0.01;  // a different heading each time
    laser.scan({0.3, 0.2, theta}, others, scan);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
}
BENCHMARK(BM_LaserScan271TwoRobots);

// One forced AMCL filter update: 2,000 particles, 60 beams, likelihood field, resampling.
void BM_AmclUpdate2000x60(benchmark::State& state) {
  AmclParams p;
  p.min_particles = p.max_particles = 2000;
  AmclLocalizer amcl(p, lab(), 2);
  amcl.initialize({0.3, 0.2, 0.4}, Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal());
  LaserScanner laser(LaserParams{}, lab(), 3);
  const LaserScan scan = laser.scan({0.3, 0.2, 0.4});
  Pose2 odom{0.0, 0.0, 0.0};
  amcl.update(odom, &scan, laser.params().mount);
  for (auto _ : state) {
    amcl.forceUpdate();
    odom.x += 1e-3;  // a small motion, so the motion model runs too
    benchmark::DoNotOptimize(amcl.update(odom, &scan, laser.params().mount));
  }
  state.counters["particles"] = static_cast<double>(amcl.particleCount());
}
BENCHMARK(BM_AmclUpdate2000x60)->Unit(benchmark::kMicrosecond);

// Exactly one AMCL update as nav2 counts it (laser update and resampling, no motion update),
// 2,000 particles x 60 beams, likelihood field, nav2's defaults: each iteration starts from a
// fresh Gaussian belief (0.2 m, 0.2 m, 0.1 rad standard deviations, drawn outside the timing)
// so the particles have a tracking filter's spread, not the collapsed set that thousands of
// repeated updates of one scan leave behind. The first update after initialize() weighs the
// scan, computes the estimate and resamples.
void BM_AmclSensorUpdateResample2000x60(benchmark::State& state) {
  AmclParams p;
  p.min_particles = p.max_particles = 2000;
  AmclLocalizer amcl(p, lab(), 2);
  LaserScanner laser(LaserParams{}, lab(), 3);
  const Pose2 truth{0.3, 0.2, 0.4};
  const LaserScan scan = laser.scan(truth);
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal();
  for (auto _ : state) {
    state.PauseTiming();
    amcl.initialize(truth, cov);
    state.ResumeTiming();
    benchmark::DoNotOptimize(amcl.update({0.0, 0.0, 0.0}, &scan, laser.params().mount));
  }
  state.counters["particles"] = static_cast<double>(amcl.particleCount());
}
BENCHMARK(BM_AmclSensorUpdateResample2000x60)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace formsim
