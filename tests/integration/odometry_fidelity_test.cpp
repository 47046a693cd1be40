// Issue 10, items 2-4: the truth moves on the exact arc a constant wheel speed traces, records
// and final metrics compare poses of one instant, and encoder noise and slip are per distance,
// so physics.rate does not change the odometry's drift.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;
using testing_support::runShipped;

const Series& series(const RobotResult& r, const std::string& name) {
  for (const Series& s : r.series)
    if (s.name == name) return s;
  throw std::out_of_range("no series " + name);
}

// Largest |odom - truth| over the recorded rows, m.
double maxRowGap(const RobotResult& r) {
  const Series& truth = series(r, "truth");
  const Series& odom = series(r, "odom");
  double worst = 0.0;
  for (std::size_t k = 0; k + 2 < truth.data.size(); k += 3)
    worst = std::max(
        worst, std::hypot(odom.data[k] - truth.data[k], odom.data[k + 1] - truth.data[k + 1]));
  return worst;
}

// eight_single with every encoder noise, slip and systematic wheel error off.
const std::vector<std::string> kClean = {"robots.solo.body.e_d=1", "robots.solo.body.e_b=1",
                                         "robots.solo.encoders.noise_density=0",
                                         "robots.solo.encoders.slip_rate=0"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

TEST(RecordAlignment, OdometryAndTruthRowsAreOneInstant) {
  // A straight drive with near-continuous encoders (1e9 ticks/rev): odometry and truth agree to
  // micrometres at every row and at the end, while the robot moves 3 mm a tick. A row whose
  // odometry were a tick older than its truth would be 3 mm off.
  const RunResult r = runShipped(
      "eight_single",
      with(kClean, {"robots.solo.localization=truth", "robots.solo.encoders.ticks_per_rev=1e9",
                    "robots.solo.path={type: line, from: [0, 0], to: [3, 0]}",
                    "robots.solo.start=[0, 0, 0]", "duration=6"}));
  const RobotResult& solo = r.robots.at(0);
  EXPECT_GT(metric(r, "solo", "distance_travelled"), 1.0);
  EXPECT_LT(maxRowGap(solo), 1e-5);
  EXPECT_LT(metric(r, "solo", "odometry_error_final"), 1e-5);
  // The final metric is the last rows' gap: both describe the run's end.
  const Series& truth = series(solo, "truth");
  const Series& odom = series(solo, "odom");
  const std::size_t last = truth.data.size() - 3;
  EXPECT_DOUBLE_EQ(
      metric(r, "solo", "odometry_error_final"),
      std::hypot(odom.data[last] - truth.data[last], odom.data[last + 1] - truth.data[last + 1]));
  EXPECT_EQ(truth.data.size() / 3, r.time.size());
}

TEST(RecordAlignment, AnOdometryEstimateRowIsTheOdometryRow) {
  // On odometry the estimate at a row's instant is that row's odometry.
  const RunResult r = runShipped("eight_single", {"duration=5"});
  const RobotResult& solo = r.robots.at(0);
  EXPECT_EQ(series(solo, "estimate").data, series(solo, "odom").data);
}

// The encoder quantisation bound. A count is floor(angle * N / 2 pi): each wheel's counted
// travel is short of the true one by less than one tick, delta = 2 pi r / N (21.65 um for
// r = 0.125 m, N = 36271). So the heading errs by less than 2 delta / b (b = 0.44 m: 98 urad)
// and the position by less than delta + 2 delta D / b after a travel D (1.93 mm for the Eight's
// 19.4 m). The odometry's midpoint rule adds D (w dt)^2 / 24, under 0.1 mm here even at 25 Hz.
double quantisationBound(const ScenarioSpec& spec, double travelled) {
  const RobotSpec& rs = spec.robots.at(0);
  const double delta = 2.0 * std::numbers::pi * rs.body.wheel_radius / rs.encoders.ticks_per_rev;
  return delta + 2.0 * delta * travelled / rs.body.wheel_separation;
}

TEST(ExactArc, NoiseFreeOdometryStaysWithinTheQuantisationBoundAtEveryRate) {
  // Before the exact arc, the truth held its heading over each tick: ~3 mm from the odometry
  // mid-run at 100 Hz, more at lower rates.
  for (const char* rate : {"25", "50", "100", "200", "400", "800"}) {
    const std::vector<std::string> sets = with(kClean, {std::string("physics.rate=") + rate});
    const ScenarioSpec spec = loadShipped("eight_single", sets);
    const RunResult r = runScenario(spec, builtinControllers());
    const double d = metric(r, "solo", "distance_travelled");
    const double bound = quantisationBound(spec, d);
    EXPECT_GT(d, 19.0) << rate << " Hz";
    EXPECT_LT(metric(r, "solo", "odometry_error_final"), bound) << rate << " Hz";
    EXPECT_LT(maxRowGap(r.robots.at(0)), bound) << rate << " Hz";
  }
}

struct Spread {
  double mean = 0, std = 0;
  int n = 0;
};

Spread finalOdometryError(const std::string& rate, int seeds) {
  // The controller steers on the truth, so every seed drives the same path; no systematic
  // errors, only the shipped encoder noise and slip. 15 s: 4.5 m of the Eight.
  std::vector<double> e;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult r =
        runShipped("eight_single", {"robots.solo.localization=truth", "robots.solo.body.e_d=1",
                                    "robots.solo.body.e_b=1", "duration=15", "physics.rate=" + rate,
                                    "seed=" + std::to_string(seed)});
    e.push_back(metric(r, "solo", "odometry_error_final"));
  }
  Spread s;
  s.n = seeds;
  for (double x : e) s.mean += x / seeds;
  for (double x : e) s.std += (x - s.mean) * (x - s.mean) / (seeds - 1);
  s.std = std::sqrt(s.std);
  return s;
}

TEST(RateIndependentNoise, OdometryDriftAgreesAcrossRates) {
  // Per-tick noise made the drift shrink like dt^0.46 (a factor 2.6 from 50 to 400 Hz). With
  // noise and slip per distance, the mean and spread over 48 seeds agree with 100 Hz's within
  // 3 standard errors (std's standard error taken as s / sqrt(2 (n - 1))).
  constexpr int kSeeds = 48;
  const Spread ref = finalOdometryError("100", kSeeds);
  EXPECT_GT(ref.mean, 1e-3);  // the noise is on: far above the quantisation
  for (const char* rate : {"50", "200", "400"}) {
    const Spread s = finalOdometryError(rate, kSeeds);
    const double se_mean = std::sqrt((s.std * s.std + ref.std * ref.std) / kSeeds);
    const double se_std = std::sqrt((s.std * s.std + ref.std * ref.std) / (2.0 * (kSeeds - 1)));
    EXPECT_NEAR(s.mean, ref.mean, 3 * se_mean) << rate << " Hz vs 100 Hz";
    EXPECT_NEAR(s.std, ref.std, 3 * se_std) << rate << " Hz vs 100 Hz";
    std::printf("%s Hz: %.2f +- %.2f mm (100 Hz: %.2f +- %.2f mm)\n", rate, 1e3 * s.mean,
                1e3 * s.std, 1e3 * ref.mean, 1e3 * ref.std);
  }
}

TEST(RateIndependentNoise, PerTickKeysAreRefusedNamingTheNewOnes) {
  const std::string file = ::testing::TempDir() + "/old_encoder_keys.yaml";
  std::ofstream(file) << "robots:\n  solo:\n    start: [0, 0, 0]\n    path: {type: line}\n"
                      << "    controller: {type: giovanni}\n"
                      << "    encoders:\n      noise: 0.01\n";
  ControllerRegistry registry = builtinControllers();
  try {
    loadScenario(file, {}, registry);
    FAIL() << "the per-tick key 'noise' was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "robots.solo.encoders.noise");
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("noise_density"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("old_encoder_keys.yaml"), std::string::npos) << e.what();
  }
  try {
    loadShipped("eight_single", {"robots.solo.encoders.slip_probability=0.001"});
    FAIL() << "the per-tick key 'slip_probability' was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("slip_rate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace formsim
