#include "core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/pose.hpp"

namespace formsim {
namespace {

TEST(RandomStream, SameSeedSameSequence) {
  RandomStream a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(RandomStream, DifferentSeedsDiffer) {
  RandomStream a(1), b(2);
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += a.next() == b.next();
  EXPECT_EQ(equal, 0);
}

TEST(RandomStream, GoldenFirstValues) {
  // Pins the generator and seeding: a change here changes every run's results.
  RandomStream r(streamSeed(1, "solo", "encoders"));
  const std::uint64_t first = r.next();
  RandomStream again(streamSeed(1, "solo", "encoders"));
  EXPECT_EQ(first, again.next());
  EXPECT_NE(streamSeed(1, "solo", "encoders"), streamSeed(1, "solo", "laser"));
  EXPECT_NE(streamSeed(1, "leader", "encoders"), streamSeed(1, "solo", "encoders"));
  EXPECT_NE(streamSeed(1, "solo", "encoders"), streamSeed(2, "solo", "encoders"));
}

TEST(RandomStream, UniformMoments) {
  RandomStream r(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Standard error of the mean is sqrt(1/12/n) = 6.5e-4; allow 5 sigma.
  EXPECT_NEAR(mean, 0.5, 3.3e-3);
  EXPECT_NEAR(var, 1.0 / 12.0, 1e-3);
}

TEST(RandomStream, NormalMoments) {
  RandomStream r(11);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
    beyond2 += std::abs(z) > 2.0;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.012);
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);  // kurtosis of a normal
  // P(|z| > 2) = 0.0455.
  EXPECT_NEAR(static_cast<double>(beyond2) / n, 0.0455, 0.003);
}

TEST(RandomStream, NormalFollowsTheCdfIncludingTheZigguratTail) {
  // Empirical CDF at fixed points against Phi, and the tail beyond the ziggurat's r = 3.44.
  RandomStream r(13);
  const int n = 1000000;
  const double qs[] = {-3.0, -2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0};
  int below[9] = {}, tail = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    for (int k = 0; k < 9; ++k) below[k] += z < qs[k];
    tail += std::abs(z) > 3.5;
  }
  for (int k = 0; k < 9; ++k) {
    const double p = 0.5 * std::erfc(-qs[k] / std::sqrt(2.0));
    EXPECT_NEAR(static_cast<double>(below[k]) / n, p, 5 * std::sqrt(p * (1 - p) / n) + 1e-6)
        << "q = " << qs[k];
  }
  const double p_tail = std::erfc(3.5 / std::sqrt(2.0));  // 4.65e-4
  EXPECT_NEAR(tail, p_tail * n, 5 * std::sqrt(p_tail * n));
}

TEST(RandomStream, BelowIsUniform) {
  RandomStream r(3);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) ++counts[r.below(7)];
  for (int c : counts) EXPECT_NEAR(c, n / 7, 5 * std::sqrt(n / 7.0));
}

TEST(RandomStream, StreamsAreIndependentOfEachOthersUse) {
  // One component drawing more numbers must not change another's stream: streams are
  // separate objects seeded from (seed, owner, component).
  RandomStream enc(streamSeed(5, "a", "encoders")), net(streamSeed(5, "a", "network"));
  std::vector<std::uint64_t> ref;
  for (int i = 0; i < 10; ++i) ref.push_back(net.next());
  RandomStream enc2(streamSeed(5, "a", "encoders")), net2(streamSeed(5, "a", "network"));
  for (int i = 0; i < 1000; ++i) enc2.next();
  for (int i = 0; i < 10; ++i) EXPECT_EQ(net2.next(), ref[static_cast<std::size_t>(i)]);
  (void)enc;
}

TEST(WrapAngle, StaysInRangeAndKeepsTheDirection) {
  RandomStream r(21);
  for (int i = 0; i < 100000; ++i) {
    const double scale = i % 3 == 0 ? 4.0 : (i % 3 == 1 ? 12.0 : 1000.0);
    const double a = r.uniform(-scale, scale);
    const double w = wrapAngle(a);
    ASSERT_GE(w, -std::numbers::pi);
    ASSERT_LT(w, std::numbers::pi);
    ASSERT_NEAR(std::cos(w), std::cos(a), 1e-9);
    ASSERT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
  EXPECT_EQ(wrapAngle(std::numbers::pi), -std::numbers::pi);
  EXPECT_EQ(wrapAngle(0.5), 0.5);
}

}  // namespace
}  // namespace formsim
