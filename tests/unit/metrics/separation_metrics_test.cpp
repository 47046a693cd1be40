// min_separation: the closest other robot over the run, reported only with company.
#include "metrics/separation_metrics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace formsim {
namespace {

TEST(SeparationMetrics, KeepsTheClosestOtherRobot) {
  SeparationMetrics m(3);
  PointGrid grid;
  std::vector<Vec2> p{{0.0, 0.0}, {3.0, 4.0}, {0.0, 10.0}};
  grid.build(p);
  m.add(0, grid);
  EXPECT_DOUBLE_EQ(m.minSeparation(), 5.0);
  p = {{0.0, 0.0}, {6.0, 8.0}, {0.0, 2.0}};
  grid.build(p);
  m.add(0, grid);
  EXPECT_DOUBLE_EQ(m.minSeparation(), 2.0);
  p = {{0.0, 0.0}, {0.0, 9.0}, {0.0, 9.0}};  // farther again: the minimum stays
  grid.build(p);
  m.add(0, grid);
  MetricMap out;
  m.write(out);
  EXPECT_DOUBLE_EQ(out.at("min_separation"), 2.0);
}

TEST(SeparationMetrics, IgnoresItself) {
  SeparationMetrics m(2);
  PointGrid grid;
  const std::vector<Vec2> p{{1.0, 1.0}, {1.0, 1.5}};
  grid.build(p);
  m.add(1, grid);
  EXPECT_DOUBLE_EQ(m.minSeparation(), 0.5);
}

TEST(SeparationMetrics, ALoneRobotReportsNone) {
  SeparationMetrics m(1);
  PointGrid grid;
  const std::vector<Vec2> p{{1.0, 1.0}};
  grid.build(p);
  m.add(0, grid);
  MetricMap out;
  m.write(out);
  EXPECT_EQ(out.count("min_separation"), 0u);
}

}  // namespace
}  // namespace formsim
