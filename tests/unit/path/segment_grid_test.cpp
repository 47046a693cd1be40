// SegmentGrid answers exactly what Path::project's exhaustive search answers (same segment,
// same bits), from whatever segment its search starts, on the shipped path shapes, long and
// multi-lap paths, random polylines and queries near, on and far from the path, and through a
// cursor along walks; and it indexes each segment once, laps that coincide once.
#include "path/segment_grid.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "path/generators.hpp"

namespace formsim {
namespace {

void expectSame(const Path& path, const Vec2& q) {
  const SegmentGrid grid(path);
  const Path::Projection a = path.project(q), b = grid.project(q);
  ASSERT_EQ(a.segment, b.segment) << q.transpose();
  ASSERT_EQ(std::bit_cast<std::uint64_t>(a.distance), std::bit_cast<std::uint64_t>(b.distance));
  ASSERT_EQ(std::bit_cast<std::uint64_t>(a.s), std::bit_cast<std::uint64_t>(b.s));
  ASSERT_EQ(a.point, b.point);
}

// Queries: around the path's points (where robots are), uniformly over and beyond its bounding
// box, and very far away.
void expectSameEverywhere(const Path& path, std::uint64_t seed, int queries = 3000) {
  const SegmentGrid grid(path);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> near(0.0, 0.3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Vec2 lo = path[0], hi = path[0];
  for (const Vec2& p : path.points()) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec2 size = (hi - lo).cwiseMax(1.0);
  for (int k = 0; k < queries; ++k) {
    Vec2 q;
    switch (k % 4) {
      case 0:
      case 1:
        q = path[static_cast<std::size_t>(unit(rng) * (path.size() - 1))] +
            Vec2(near(rng), near(rng));
        break;
      case 2:
        q = lo - 0.5 * size + Vec2(unit(rng) * 2 * size.x(), unit(rng) * 2 * size.y());
        break;
      default:
        q = Vec2(unit(rng) - 0.5, unit(rng) - 0.5) * 2e4;
    }
    const Path::Projection a = path.project(q);
    // With no hint, and started from any segment: the answer's own, its neighbour, one at
    // random, the last, and indices past the end (ignored).
    const std::size_t segments = path.size() - 1;
    for (const std::size_t hint :
         {std::size_t{0}, a.segment, (a.segment + 1) % segments,
          static_cast<std::size_t>(unit(rng) * static_cast<double>(segments)), segments - 1,
          segments, std::numeric_limits<std::size_t>::max()}) {
      const Path::Projection b = hint == 0 ? grid.project(q) : grid.project(q, hint);
      ASSERT_EQ(a.segment, b.segment)
          << "query " << k << " at " << q.transpose() << " hint " << hint;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a.distance), std::bit_cast<std::uint64_t>(b.distance));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a.s), std::bit_cast<std::uint64_t>(b.s));
      ASSERT_EQ(a.point, b.point);
    }
  }
}

TEST(SegmentGrid, SameAsTheExhaustiveSearchOnShippedShapes) {
  expectSameEverywhere(makeEight({}), 1);
  expectSameEverywhere(makeCircle({}), 2);
  expectSameEverywhere(makeRectangle({}), 3);
  expectSameEverywhere(makeLine({}), 4);
  // The Eight's crossing: both branches at the same distance, the lower segment wins.
  expectSame(makeEight({}), Vec2::Zero());
  expectSame(makeEight({}), Vec2(0.0, 1e-3));
}

TEST(SegmentGrid, SameOnLongAndMultiLapPaths) {
  EightParams eight;
  eight.laps = 40;
  expectSameEverywhere(makeEight(eight), 5);
  CircleParams circle;
  circle.laps = 100;
  expectSameEverywhere(makeCircle(circle), 6);
  LineParams line;
  line.to = {5000.0, 30.0};
  line.spacing = 0.05;  // 10^5 points
  expectSameEverywhere(Path(makeLine(line)), 7, 2000);
}

TEST(SegmentGrid, SameOnRandomPolylines) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> step(0.0, 0.4);
  std::uniform_real_distribution<double> jump(-20.0, 20.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Vec2> pts{Vec2::Zero()};
    const int n = 2 + trial * 25;
    for (int i = 1; i < n; ++i) {
      // Mostly short steps, sometimes a long jump: cells must hold long segments too.
      const Vec2 d = i % 17 == 0 ? Vec2(jump(rng), jump(rng)) : Vec2(step(rng), step(rng));
      pts.push_back(pts.back() + d);
    }
    if (trial % 5 == 0)
      for (int i = 0; i < n; ++i) pts.push_back(pts[static_cast<std::size_t>(i)]);  // a 2nd lap
    expectSameEverywhere(Path(pts), 100 + trial, 400);
  }
}

TEST(SegmentGrid, DegeneratePaths) {
  expectSame(Path({Vec2(1, 2)}), Vec2(3, 4));              // one point
  expectSame(Path({Vec2(0, 0), Vec2(0, 5)}), Vec2(3, 4));  // a vertical segment: a column
  expectSame(Path({Vec2(0, 0), Vec2(5, 0), Vec2(10, 0)}), Vec2(7, -1));  // along a line
}

TEST(SegmentGrid, CoincidentLapsAreIndexedOnceAndCellsStayBounded) {
  CircleParams one, many;
  many.laps = 200;
  const Path a = makeCircle(one), b = makeCircle(many);
  ASSERT_GT(b.size(), 150 * a.size());
  const SegmentGrid ga(a), gb(b);
  // Every lap after the first repeats the first one's points exactly: nothing more to index.
  EXPECT_EQ(ga.entryCount(), gb.entryCount());
  LineParams line;
  line.to = {5000.0, 30.0};
  line.spacing = 0.05;
  const Path long_line = makeLine(line);
  const SegmentGrid g(long_line);
  EXPECT_LE(g.cellCount(), 3 * long_line.size() + 1);
  EXPECT_LE(g.entryCount(), 8 * long_line.size() + 64);
}

// A point walking along a path, as a robot does tick by tick, projected through one cursor:
// every answer is the exhaustive search's, bit for bit, through small steps, steps across the
// cursor's margin, jumps (a kidnapping) and far excursions. Most steps are answered by the
// cursor's segments alone, which the walk checks by the cursor's state.
void expectSameAlongWalks(const Path& path, std::uint64_t seed, int steps, double held_at_least) {
  const SegmentGrid grid(path);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> offset(0.0, 0.05), wobble(0.0, 0.003);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SegmentGrid::Cursor cursor;
  double s = 0.0;
  int held = 0;
  Vec2 q = path[0];
  for (int k = 0; k < steps; ++k) {
    const double roll = unit(rng);
    if (roll < 0.01) {  // a jump anywhere along the path, or far off it
      s = unit(rng) * path.length();
      q = path.pointAt(s) + (roll < 0.005 ? Vec2(offset(rng), offset(rng)) : Vec2(40.0, -25.0));
    } else if (roll < 0.05) {  // a step of about a cell
      q += Vec2(0.3 * offset(rng), 0.3 * offset(rng));
    } else {  // along the path, a few mm a step, a few cm off it
      s = std::fmod(s + 0.003, path.length());
      q = 0.9 * q + 0.1 * (path.pointAt(s) + Vec2(offset(rng), offset(rng))) +
          Vec2(wobble(rng), wobble(rng));
    }
    const bool was_filled = cursor.clear >= 0.0;
    const Vec2 was_at = cursor.at;
    const Path::Projection a = path.project(q), b = grid.project(q, cursor);
    ASSERT_EQ(a.segment, b.segment) << "step " << k << " at " << q.transpose();
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.distance), std::bit_cast<std::uint64_t>(b.distance))
        << "step " << k;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.s), std::bit_cast<std::uint64_t>(b.s));
    ASSERT_EQ(a.point, b.point);
    held += was_filled && cursor.at == was_at;  // answered without a search
  }
  EXPECT_GE(held, held_at_least * steps) << held << " of " << steps;
}

TEST(SegmentGrid, ACursorGivesTheExhaustiveSearchsAnswerAlongAWalk) {
  expectSameAlongWalks(makeEight({}), 21, 20000, 0.8);
  EightParams eight;
  eight.laps = 5;
  expectSameAlongWalks(makeEight(eight), 22, 20000, 0.8);  // laps that coincide
  CircleParams circle;
  circle.laps = 3;
  expectSameAlongWalks(makeCircle(circle), 23, 20000, 0.8);
  expectSameAlongWalks(makeRectangle({}), 24, 20000, 0.8);
  expectSameAlongWalks(makeCircle({}).resampled(0.002), 25, 5000, 0.2);  // more near than it holds
}

// Where more segments are within the margin than the cursor holds (the centre of a circle is
// as near every one of them), each query is still answered by a search, and right.
TEST(SegmentGrid, ACursorThatCannotHoldItsSegmentsSearches) {
  const Path circle = makeCircle({});
  const SegmentGrid grid(circle);
  SegmentGrid::Cursor cursor;
  const Vec2 centre = 0.5 * (circle[0] + circle[circle.size() / 2]);
  for (int k = 0; k < 200; ++k) {
    const Vec2 q = centre + Vec2(1e-4 * k, 0.0);
    const Path::Projection a = circle.project(q), b = grid.project(q, cursor);
    ASSERT_EQ(a.segment, b.segment) << k;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.distance), std::bit_cast<std::uint64_t>(b.distance));
  }
}

}  // namespace
}  // namespace formsim
