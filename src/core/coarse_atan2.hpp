// An atan2 that is cheap and bounded in error, for culling: callers widen what they select by
// kCoarseAtan2Error, so a coarse bearing never drops a candidate (the laser's beams a box can
// cross). Not for anything a result is computed from.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace formsim {

/// The largest |coarseAtan2(y, x) - atan2(y, x)| (rad): the polynomial's bound (Abramowitz &
/// Stegun 4.4.49) with room for rounding; checked densely by core_test.
inline constexpr double kCoarseAtan2Error = 2e-5;

/// atan2(y, x) in [-pi, pi] within kCoarseAtan2Error: the angle folded into [0, pi / 4] by the
/// octant's symmetries, where a polynomial in the tangent approximates it. 0 at the origin.
inline double coarseAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay);
  if (hi == 0.0) return 0.0;
  const double t = std::min(ax, ay) / hi, t2 = t * t;
  double a =
      t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
  if (ay > ax) a = 0.5 * std::numbers::pi - a;
  if (x < 0.0) a = std::numbers::pi - a;
  return y < 0.0 ? -a : a;
}

}  // namespace formsim
