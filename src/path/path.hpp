// A path is a polyline of points in the world plane. It owns its points and their cumulative
// arc length; everything that measures along a path ((3.1)-(3.4), cross-track error) lives here.
#pragma once

#include <cstddef>
#include <vector>

#include "core/pose.hpp"

namespace formsim {

class Path {
 public:
  Path() = default;
  /// Consecutive duplicate points are dropped (a zero-length segment has no heading).
  explicit Path(std::vector<Vec2> points);

  const std::vector<Vec2>& points() const { return points_; }
  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const Vec2& operator[](std::size_t i) const { return points_[i]; }

  /// Total length, metres.
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  /// Arc length from the first point to point i, metres ((3.1) summed from 0).
  double arcLengthAt(std::size_t i) const { return cumulative_[i]; }
  /// The point at arc length s (clamped to the path).
  Vec2 pointAt(double s) const;
  /// Index of the segment holding arc length s (clamped to the path; needs two points).
  std::size_t segmentAt(double s) const;
  /// Heading of segment i (from point i to i+1), radians.
  double segmentHeading(std::size_t i) const;

  struct Projection {
    double distance = 0.0;      ///< Euclidean distance to the path, metres
    double s = 0.0;             ///< arc length of the closest point, metres
    std::size_t segment = 0;    ///< index of the segment holding the closest point
    Vec2 point = Vec2::Zero();  ///< the closest point
  };
  /// Closest point over the whole path. A path of one point projects onto that point.
  /// `hint`, the segment closest at the previous call, only speeds the search up: segments
  /// whose bounding box is farther than the best so far are skipped, and a good first guess
  /// makes that prune most of them. The result does not depend on it, nor on the order in
  /// which segments are looked at (ties go to the lower index).
  Projection project(const Vec2& p, std::size_t hint = 0) const;
  /// Closest point among segments overlapping [s_lo, s_hi]; for tracking progress along a path
  /// that crosses itself (the Eight), where the global closest point may lie on the other branch.
  Projection projectWithin(const Vec2& p, double s_lo, double s_hi) const;

  /// One step of the exhaustive search: segment i replaces `best` if it is nearer to p, or as
  /// near with a lower index. Indexes over the segments (SegmentGrid) call it on candidates, so
  /// that they give exactly project()'s answer.
  void refine(const Vec2& p, std::size_t i, Projection& best) const { consider(p, i, best); }

  /// A copy in which no segment is longer than `max_segment` metres (> 0): long segments are
  /// split into equal parts; existing points are kept.
  Path resampled(double max_segment) const;

  void append(const Vec2& p);
  /// Room for n points without reallocating (a track that grows during a run).
  void reserve(std::size_t n) {
    points_.reserve(n);
    cumulative_.reserve(n);
    boxes_.reserve(n);
  }

 private:
  Projection projectSegments(const Vec2& p, std::size_t first, std::size_t last) const;
  void consider(const Vec2& p, std::size_t i, Projection& best) const;

  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Vec2> points_;
  std::vector<double> cumulative_;
  std::vector<Box> boxes_;  // bounding box of segment i
};

/// Distance from point p to segment [a, b] and the parameter t in [0, 1] of the closest point.
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b, double* t = nullptr);

}  // namespace formsim
