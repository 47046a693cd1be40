#include "path/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace formsim {

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b, double* t_out) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  if (t_out) *t_out = t;
  return (a + t * ab - p).norm();
}

Path::Path(std::vector<Vec2> points) {
  points_.reserve(points.size());
  cumulative_.reserve(points.size());
  for (const Vec2& p : points) append(p);
}

void Path::append(const Vec2& p) {
  if (!points_.empty() && points_.back() == p) return;
  if (!points_.empty()) {
    const Vec2& q = points_.back();
    boxes_.push_back({std::min(p.x(), q.x()), std::min(p.y(), q.y()), std::max(p.x(), q.x()),
                      std::max(p.y(), q.y())});
  }
  cumulative_.push_back(points_.empty() ? 0.0 : cumulative_.back() + (p - points_.back()).norm());
  points_.push_back(p);
}

Vec2 Path::pointAt(double s) const {
  if (points_.empty()) throw std::logic_error("Path::pointAt on an empty path");
  if (s <= 0.0 || points_.size() == 1) return points_.front();
  if (s >= length()) return points_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin()) - 1;
  const double seg = cumulative_[i + 1] - cumulative_[i];
  return points_[i] + (s - cumulative_[i]) / seg * (points_[i + 1] - points_[i]);
}

std::size_t Path::segmentAt(double s) const {
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i =
      it == cumulative_.begin() ? 0 : static_cast<std::size_t>(it - cumulative_.begin()) - 1;
  return std::min(i, points_.size() - 2);
}

double Path::segmentHeading(std::size_t i) const {
  const Vec2 d = points_[i + 1] - points_[i];
  return std::atan2(d.y(), d.x());
}

void Path::consider(const Vec2& p, std::size_t i, Projection& best) const {
  // A segment whose bounding box is clearly farther than the best so far cannot win. "Clearly":
  // the box distance and the segment distance are rounded differently (a shared vertex is
  // a + 1 * (b - a) for one segment and b for the next), so a box within rounding of the best
  // is looked at; otherwise which of two such segments wins would depend on the search order.
  const Box& b = boxes_[i];
  const double dx = std::max({b.x0 - p.x(), 0.0, p.x() - b.x1});
  const double dy = std::max({b.y0 - p.y(), 0.0, p.y() - b.y1});
  if (dx * dx + dy * dy > best.distance * best.distance * (1.0 + 1e-9) + 1e-300) return;
  double t = 0.0;
  const double d = pointSegmentDistance(p, points_[i], points_[i + 1], &t);
  // Ties go to the lower index, so the answer does not depend on the search order.
  if (d < best.distance || (d == best.distance && i < best.segment)) {
    best.distance = d;
    best.segment = i;
    best.s = cumulative_[i] + t * (cumulative_[i + 1] - cumulative_[i]);
    best.point = points_[i] + t * (points_[i + 1] - points_[i]);
  }
}

Path::Projection Path::projectSegments(const Vec2& p, std::size_t first, std::size_t last) const {
  Projection best;
  best.distance = std::numeric_limits<double>::infinity();
  if (points_.size() == 1) {
    best.distance = (p - points_[0]).norm();
    best.point = points_[0];
    return best;
  }
  for (std::size_t i = first; i <= last; ++i) consider(p, i, best);
  return best;
}

Path::Projection Path::project(const Vec2& p, std::size_t hint) const {
  if (points_.empty()) throw std::logic_error("Path::project on an empty path");
  if (points_.size() < 2) return projectSegments(p, 0, 0);
  Projection best;
  best.distance = std::numeric_limits<double>::infinity();
  const std::size_t n = points_.size() - 1;
  consider(p, std::min(hint, n - 1), best);
  for (std::size_t i = 0; i < n; ++i) consider(p, i, best);
  return best;
}

Path::Projection Path::projectWithin(const Vec2& p, double s_lo, double s_hi) const {
  if (points_.size() < 2) return project(p);
  // Segments [i, i+1] with cumulative_[i+1] >= s_lo and cumulative_[i] <= s_hi.
  const auto lo = std::lower_bound(cumulative_.begin() + 1, cumulative_.end(), s_lo);
  std::size_t first = static_cast<std::size_t>(lo - cumulative_.begin()) - 1;
  const auto hi = std::upper_bound(cumulative_.begin(), cumulative_.end() - 1, s_hi);
  std::size_t last = static_cast<std::size_t>(hi - cumulative_.begin());
  last = last == 0 ? 0 : last - 1;
  first = std::min(first, points_.size() - 2);
  last = std::clamp(last, first, points_.size() - 2);
  return projectSegments(p, first, last);
}

Path Path::resampled(double max_segment) const {
  if (!(max_segment > 0.0)) throw std::invalid_argument("max_segment must be > 0");
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    out.push_back(points_[i]);
    const double len = cumulative_[i + 1] - cumulative_[i];
    const int parts = static_cast<int>(std::ceil(len / max_segment - 1e-12));
    for (int k = 1; k < parts; ++k) {
      out.push_back(points_[i] + (static_cast<double>(k) / parts) * (points_[i + 1] - points_[i]));
    }
  }
  if (!points_.empty()) out.push_back(points_.back());
  return Path(std::move(out));
}

}  // namespace formsim
