// Where robots may start relative to each other: bodies may touch but not overlap, checked for
// thousands of robots through a grid, with the same answer as comparing every pair.
#include "scenario/start_check.hpp"

#include <gtest/gtest.h>

#include <random>

namespace formsim {
namespace {

RobotSpec robotAt(double x, double y, double theta) {
  RobotSpec r;
  r.start = {x, y, theta};
  return r;
}

// A block of robots side by side, each body exactly touching its neighbours.
std::vector<RobotSpec> touchingBlock(int columns, int rows) {
  const VolksbotParams body;
  std::vector<RobotSpec> v;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) v.push_back(robotAt(i * body.length, j * body.width, 0.0));
  return v;
}

TEST(StartCheck, TouchingBodiesDoNotOverlap) {
  EXPECT_FALSE(overlappingStarts(touchingBlock(40, 50)));
  EXPECT_FALSE(overlappingStarts({robotAt(0, 0, 0)}));
}

TEST(StartCheck, FindsTheOverlappingPairAmongThousands) {
  std::vector<RobotSpec> v = touchingBlock(40, 50);
  v[1234].start.x += 0.01;  // into its right neighbour
  const auto pair = overlappingStarts(v);
  ASSERT_TRUE(pair);
  EXPECT_EQ(*pair, std::make_pair(std::size_t{1234}, std::size_t{1235}));
}

TEST(StartCheck, TheWholeBodyCountsNotItsInscribedCircle) {
  // 0.56 m apart along the 0.58 m body: the 0.26 m inscribed circles are apart, the boxes not.
  EXPECT_TRUE(overlappingStarts({robotAt(0, 0, 0), robotAt(0.56, 0, 0)}));
  // Turned by 90° the second body reaches only 0.26 m back: apart.
  EXPECT_FALSE(overlappingStarts({robotAt(0, 0, 0), robotAt(0.56, 0, 1.5708)}));
}

// The grid gives what comparing every pair gives, on random crowds of mixed sizes.
TEST(StartCheck, SameAsEveryPair) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-8.0, 8.0), ang(-3.2, 3.2), size(0.2, 1.2);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<RobotSpec> v;
    for (int i = 0; i < 12; ++i) {
      RobotSpec r = robotAt(pos(rng), pos(rng), ang(rng));
      r.body.length = size(rng);
      r.body.width = size(rng);
      v.push_back(r);
    }
    std::optional<std::pair<std::size_t, std::size_t>> brute;
    for (std::size_t i = 0; i < v.size() && !brute; ++i)
      for (std::size_t j = i + 1; j < v.size() && !brute; ++j)
        if (overlappingStarts({v[i], v[j]})) brute = std::make_pair(i, j);
    EXPECT_EQ(overlappingStarts(v), brute) << "trial " << trial;
  }
}

}  // namespace
}  // namespace formsim
