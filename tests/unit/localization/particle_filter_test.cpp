// KLD bound and quantile, systematic resampling, the odometry motion model, clustering.
#include "localization/particle_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/kld.hpp"
#include "localization/motion_model.hpp"

namespace formsim {
namespace {

TEST(Kld, NormalQuantile) {
  // Reference values of the standard normal quantile (tables / R's qnorm).
  EXPECT_NEAR(inverseNormalCdf(0.99), 2.326348, 1e-6);
  EXPECT_NEAR(inverseNormalCdf(0.99), 2.3263478740408408, 1e-12);
  EXPECT_NEAR(inverseNormalCdf(0.975), 1.9599639845400540, 1e-12);
  EXPECT_NEAR(inverseNormalCdf(0.5), 0.0, 1e-15);
  EXPECT_NEAR(inverseNormalCdf(0.001), -3.0902323061678132, 1e-12);
  EXPECT_NEAR(inverseNormalCdf(1e-10), -6.3613409024040557, 1e-9);
  EXPECT_THROW(inverseNormalCdf(1.0), std::domain_error);
}

TEST(Kld, BoundEqualsClosedForm) {
  const double z = 2.326348;  // pf_z = 0.99
  for (std::size_t k : {2u, 3u, 10u, 57u, 100u, 1000u}) {
    const double km1 = static_cast<double>(k) - 1.0;
    const double wh = 1.0 - 2.0 / (9.0 * km1) + std::sqrt(2.0 / (9.0 * km1)) * z;
    const double expect = km1 / (2.0 * 0.05) * wh * wh * wh;
    EXPECT_NEAR(kldBound(k, 0.05, inverseNormalCdf(0.99)), expect, 1e-5 * expect) << k;
  }
  // The bound is the Wilson-Hilferty form of chi2_{k-1, pf_z} / (2 err): compare with exact
  // chi-square quantiles from tables (chi2_{1,0.99} = 6.6349, chi2_{9,0.99} = 21.666,
  // chi2_{99,0.99} = 134.642); Wilson-Hilferty is within 1 % there.
  EXPECT_NEAR(kldBound(2, 0.05, z) / (6.6349 / 0.1), 1.0, 0.01);
  EXPECT_NEAR(kldBound(10, 0.05, z) / (21.666 / 0.1), 1.0, 0.01);
  EXPECT_NEAR(kldBound(100, 0.05, z) / (134.642 / 0.1), 1.0, 0.001);
  EXPECT_EQ(kldBound(1, 0.05, z), 0.0);
}

TEST(Systematic, CopiesWithinOneOfExpectation) {
  RandomStream rng(5);
  const std::size_t m = 50, n = 1000;
  std::vector<double> w(m);
  double total = 0.0;
  for (double& x : w) total += (x = rng.uniform() * rng.uniform());
  for (double& x : w) x /= total;
  std::vector<std::size_t> idx(n);
  for (int rep = 0; rep < 20; ++rep) {
    systematicResample(w, rng.uniform(), idx);
    std::vector<double> count(m, 0.0);
    for (std::size_t i : idx) count[i] += 1.0;
    double chi2 = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      const double e = n * w[i];
      ASSERT_LE(std::abs(count[i] - e), 1.0 + 1e-9) << i;
      chi2 += (count[i] - e) * (count[i] - e) / e;
    }
    // Multinomial resampling would give chi2 ~ 49 +- 10; systematic stays far below even the
    // 1 % critical value of chi-square(49), 74.9.
    EXPECT_LT(chi2, 74.9);
    // Picks are in index order (one pass over the cumulative weights).
    EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
  }
}

TEST(MotionModel, StepDecomposition) {
  const OdometryStep s = OdometryStep::between({1.0, 1.0, 0.5}, {1.0 + 0.6, 1.0 + 0.8, 1.5});
  EXPECT_NEAR(s.trans, 1.0, 1e-12);
  EXPECT_NEAR(s.rot1, std::atan2(0.8, 0.6) - 0.5, 1e-12);
  EXPECT_NEAR(s.rot2, 1.0 - s.rot1, 1e-12);
  // Backwards: rot1 = pi, but it counts as no rotation for the noise.
  const OdometryStep b = OdometryStep::between({0, 0, 0}, {-0.5, 0, 0});
  EXPECT_NEAR(std::abs(b.rot1), std::numbers::pi, 1e-12);
  EXPECT_NEAR(b.rot1_noise, 0.0, 1e-12);
  // Below 1 cm of translation rot1 is 0 and the whole turn is rot2.
  const OdometryStep r = OdometryStep::between({0, 0, 0}, {0.005, 0.0, 0.7});
  EXPECT_EQ(r.rot1, 0.0);
  EXPECT_NEAR(r.rot2, 0.7, 1e-12);
}

TEST(MotionModel, SampleMomentsMatchVarianceFormulas) {
  // Small enough that the sampled translation never turns negative (which would flip the
  // recovered rot1 by pi): std(trans) = 0.11 m for trans = 0.85 m.
  DifferentialMotionModel model{0.05, 0.02, 0.01, 0.01};
  const Pose2 start{1.0, 2.0, 0.3};
  const OdometryStep s = OdometryStep::between({0, 0, 0}, {0.8, 0.3, 0.9});
  RandomStream rng(3);
  const int n = 200000;
  double m[3] = {0, 0, 0}, q[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const Pose2 p = model.sample(start, s, rng);
    // Recover the sampled (rot1, trans, rot2) from the end pose.
    const double dx = p.x - start.x, dy = p.y - start.y;
    const double r1 = wrapAngle(std::atan2(dy, dx) - start.theta);
    const double t = std::hypot(dx, dy);
    const double r2 = wrapAngle(p.theta - start.theta - r1);
    const double v[3] = {r1 - s.rot1, t - s.trans, r2 - s.rot2};
    for (int k = 0; k < 3; ++k) {
      m[k] += v[k];
      q[k] += v[k] * v[k];
    }
  }
  const double r1 = s.rot1, r2 = s.rot2, tr = s.trans;
  const double var[3] = {0.05 * r1 * r1 + 0.02 * tr * tr,
                         0.01 * tr * tr + 0.01 * (r1 * r1 + r2 * r2),
                         0.05 * r2 * r2 + 0.02 * tr * tr};
  for (int k = 0; k < 3; ++k) {
    const double mean = m[k] / n, v = q[k] / n - mean * mean;
    EXPECT_NEAR(mean, 0.0, 5.0 * std::sqrt(var[k] / n)) << k;
    EXPECT_NEAR(v / var[k], 1.0, 0.02) << k;  // std error of a variance ratio: sqrt(2/n) = 0.3 %
  }
}

TEST(MotionModel, BackwardMotionNoiseComesFromTranslationOnly) {
  DifferentialMotionModel model{0.3, 0.02, 0.1, 0.0};
  const OdometryStep s = OdometryStep::between({0, 0, 0}, {-0.5, 0, 0});
  RandomStream rng(4);
  const int n = 100000;
  double q = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = model.sample({0, 0, 0}, s, rng).theta;
    const double e = wrapAngle(th - 0.0);  // rot1 + rot2 = 0 (mod 2 pi)
    q += e * e;
  }
  // Heading noise = rot1 noise + rot2 noise, each with variance alpha2 trans^2 (alpha1 gets 0
  // from the folded pi turn): 2 * 0.02 * 0.25 = 0.01. Without the fold it would be ~ 3.
  EXPECT_NEAR(q / n, 0.01, 0.0005);
}

TEST(ParticleFilter, ClusteringPicksTheHeavierCluster) {
  FilterParams fp;
  fp.min_particles = 10;
  fp.max_particles = 100;
  ParticleFilter pf(fp);
  RandomStream rng(1);
  pf.initGaussian({0, 0, 0}, Eigen::Matrix3d::Identity() * 1e-4, rng);
  auto ps = pf.particles();
  // 60 particles near (1, 1, 0.1) and 40 near (-3, 2, -2); equal weights.
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double jx = 0.01 * static_cast<double>(i % 5), jy = 0.01 * static_cast<double>(i % 3);
    ps[i].pose = i < 60 ? Pose2{1.1 + jx, 1.1 + jy, 0.1} : Pose2{-3.1 - jx, 2.1, -2.0};
    ps[i].weight = 0.01;
  }
  const PoseHypothesis& h = pf.computeEstimate();
  EXPECT_EQ(pf.hypotheses().size(), 2u);
  EXPECT_NEAR(h.weight, 0.6, 1e-12);
  EXPECT_NEAR(h.mean.x, 1.1 + 0.02, 1e-12);
  EXPECT_NEAR(h.mean.y, 1.1 + 0.01, 1e-12);
  EXPECT_NEAR(h.mean.theta, 0.1, 1e-12);
  // x variance: jx uniform over {0, .01, .02, .03, .04} -> 2e-4.
  EXPECT_NEAR(h.covariance(0, 0), 2e-4, 1e-12);
}

TEST(ParticleFilter, HeadingClusterWrapsAroundPi) {
  FilterParams fp;
  fp.min_particles = 10;
  fp.max_particles = 100;
  ParticleFilter pf(fp);
  RandomStream rng(1);
  pf.initGaussian({0, 0, std::numbers::pi}, Eigen::Matrix3d::Identity() * 1e-3, rng);
  const PoseHypothesis& h = pf.computeEstimate();
  // Particles straddle +-pi: one cluster, circular mean near pi.
  EXPECT_EQ(pf.hypotheses().size(), 1u);
  EXPECT_NEAR(std::abs(wrapAngle(h.mean.theta - std::numbers::pi)), 0.0, 0.01);
  EXPECT_NEAR(h.covariance(2, 2), 1e-3, 3e-4);
}

TEST(ParticleFilter, KldResampleSizeFollowsTheBound) {
  FilterParams fp;
  fp.min_particles = 100;
  fp.max_particles = 5000;
  ParticleFilter pf(fp);
  RandomStream rng(2);
  OccupancyMap m;
  m.width = m.height = 10;
  m.cells.assign(100, 0);
  const FreeSpaceSampler free(m);
  // A wide belief over many bins gets many particles; the count is the KLD bound of the bins
  // the new set occupies (or a little more, never less), clamped.
  pf.initGaussian({0, 0, 0}, Eigen::Vector3d(1.0, 1.0, 0.5).asDiagonal(), rng);
  pf.resample(free, rng);
  BinTable bins(5000);
  for (const Particle& p : pf.particles()) bins.insert(PoseBin::of(p.pose).key());
  const double bound = kldBound(bins.size(), fp.pf_err, inverseNormalCdf(fp.pf_z));
  EXPECT_GE(static_cast<double>(pf.particles().size()), std::min(bound, 5000.0));
  EXPECT_GT(pf.particles().size(), 1000u);
  // A tight belief in the middle of one bin shrinks to the minimum.
  pf.initGaussian({0.25, 0.25, -std::numbers::pi + 0.087}, Eigen::Matrix3d::Identity() * 1e-6, rng);
  pf.resample(free, rng);
  EXPECT_EQ(pf.particles().size(), 100u);
}

// The Augmented-MCL averages start as the running mean (bias-corrected exponential averages),
// so the likelihood of the first, unconverged belief does not hold w_slow down for 1/alpha_slow
// updates; a drop in the likelihood then shows as w_fast < w_slow at once.
TEST(ParticleFilter, RecoveryAveragesStartAtTheRunningMean) {
  FilterParams fp;
  fp.min_particles = fp.max_particles = 10;
  fp.alpha_slow = 0.001;
  fp.alpha_fast = 0.1;
  ParticleFilter pf(fp);
  RandomStream rng(3);
  pf.initGaussian({0, 0, 0}, Eigen::Matrix3d::Identity() * 0.01, rng);
  // Every particle has likelihood x, so w_avg = x (exponent 1).
  const auto feed = [&pf](double x) {
    for (double& l : pf.likelihoodBuffer()) l = std::log(x);
    pf.applyLogLikelihoods(1.0);
  };
  feed(0.5);
  EXPECT_DOUBLE_EQ(pf.wSlow(), 0.5);
  EXPECT_DOUBLE_EQ(pf.wFast(), 0.5);
  for (int k = 0; k < 99; ++k) feed(0.9);
  // Bias-corrected: sum_k (1 - a)^(100 - k) x_k / sum_k (1 - a)^(100 - k) ~ (0.5 + 99 0.9) / 100
  // (a plain average seeded with 0.5 would be at 0.54).
  EXPECT_NEAR(pf.wSlow(), 0.896, 0.001);
  EXPECT_NEAR(pf.wFast(), 0.9, 1e-4);
  EXPECT_EQ(pf.recoveryProbability(), 0.0);
  for (int k = 0; k < 10; ++k) feed(0.6);
  EXPECT_NEAR(pf.wFast(), 0.6 + 0.3 * std::pow(0.9, 10), 1e-4);
  EXPECT_GT(pf.recoveryProbability(), 0.15);  // 1 - 0.705 / 0.869
}

}  // namespace
}  // namespace formsim
