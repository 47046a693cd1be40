#include "path/generators.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/config_error.hpp"

namespace formsim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Builds a polyline piece by piece like a turtle: straights and arcs with their own spacing.
class Turtle {
 public:
  Turtle(Vec2 start, double heading) : pos_(start), heading_(heading) { points_.push_back(pos_); }

  void straight(double length, double spacing) {
    const int n = std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
    const Vec2 start = pos_;
    const Vec2 dir(std::cos(heading_), std::sin(heading_));
    for (int k = 1; k <= n; ++k) points_.push_back(start + (length * k / n) * dir);
    pos_ = start + length * dir;
  }

  // turn > 0 turns left (counter-clockwise), radians.
  void arc(double turn, double radius, double spacing) {
    const double side = turn > 0 ? 1.0 : -1.0;
    const Vec2 center = pos_ + side * radius * Vec2(-std::sin(heading_), std::cos(heading_));
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::abs(turn) * radius / spacing - 1e-9)));
    const double h0 = heading_;
    for (int k = 1; k <= n; ++k) {
      const double h = h0 + turn * k / n;
      points_.push_back(center + side * radius * Vec2(std::sin(h), -std::cos(h)));
    }
    heading_ = h0 + turn;
    pos_ = points_.back();
  }

  std::vector<Vec2> take() { return std::move(points_); }

 private:
  Vec2 pos_;
  double heading_;
  std::vector<Vec2> points_;
};

// `laps` times round a closed lap (its first point repeated, up to rounding, as its last): the
// later laps are the first one's points exactly, so that every lap is the same polyline, not a
// copy that drifted by the rounding of continued integration (and SegmentGrid indexes a point
// of the track once, however many laps pass it).
std::vector<Vec2> repeatLaps(std::vector<Vec2> lap, int laps) {
  if (laps <= 1 || lap.size() < 2) return lap;
  if ((lap.back() - lap.front()).norm() < 1e-9) lap.back() = lap.front();
  std::vector<Vec2> out;
  out.reserve(lap.size() + static_cast<std::size_t>(laps - 1) * (lap.size() - 1));
  out = lap;
  for (int k = 1; k < laps; ++k) out.insert(out.end(), lap.begin() + 1, lap.end());
  return out;
}

// Displacement of an arc starting at the origin with heading h0.
Vec2 arcDisplacement(double h0, double turn, double radius) {
  const double side = turn > 0 ? 1.0 : -1.0;
  const double h1 = h0 + turn;
  return side * radius * (Vec2(-std::sin(h0), std::cos(h0)) + Vec2(std::sin(h1), -std::cos(h1)));
}

}  // namespace

Path makeEight(const EightParams& p) {
  if (!(p.radius > 0.0)) throw std::invalid_argument("radius must be > 0");
  if (!(p.big_curve_angle > 270.0 && p.big_curve_angle <= 330.0))
    throw std::invalid_argument("big_curve_angle must be in (270, 330] degrees");
  if (!(p.spacing_straight > 0.0) || !(p.spacing_curve > 0.0))
    throw std::invalid_argument("spacings must be > 0");
  if (p.laps < 1) throw std::invalid_argument("laps must be >= 1");

  // Right lobe: straight S0 at 45 deg, big right curve A, small left curve a = A - 270 deg,
  // straight S2; it must end at the origin heading 135 deg. S0 and S2 solve the closure
  // S0*u0 + S2*u2 = -(arc displacements), a 2x2 linear system.
  const double h0 = 45.0 * kDeg;
  const double big = p.big_curve_angle * kDeg;
  const double small = big - 270.0 * kDeg;
  const double h1 = h0 - big;
  const double h2 = h1 + small;
  const Vec2 arcs = arcDisplacement(h0, -big, p.radius) + arcDisplacement(h1, small, p.radius);
  Eigen::Matrix2d m;
  m << std::cos(h0), std::cos(h2), std::sin(h0), std::sin(h2);
  const Vec2 lengths = m.inverse() * (-arcs);
  const double s0 = lengths.x(), s2 = std::max(0.0, lengths.y());
  if (s0 <= 0.0) throw std::invalid_argument("big_curve_angle gives no closed Eight");

  Turtle t(Vec2::Zero(), h0);
  for (double mirror : {1.0, -1.0}) {
    // The left lobe mirrors the right one about the y axis: turns change sign.
    t.straight(s0, p.spacing_straight);
    t.arc(-mirror * big, p.radius, p.spacing_curve);
    t.arc(mirror * small, p.radius, p.spacing_curve);
    if (s2 > 1e-9) t.straight(s2, p.spacing_straight);
  }
  std::vector<Vec2> pts = t.take();
  // Closure is exact up to rounding; snap the returns to the origin (the middle of the lap and
  // its end) so that the lobes and the laps meet there.
  for (Vec2& q : pts)
    if (q.norm() < 1e-9) q = Vec2::Zero();
  return Path(repeatLaps(std::move(pts), p.laps));
}

Path makeLine(const LineParams& p) {
  const Vec2 d = p.to - p.from;
  if (d.norm() <= 0.0) throw std::invalid_argument("line from and to must differ");
  Turtle t(p.from, std::atan2(d.y(), d.x()));
  t.straight(d.norm(), p.spacing);
  return Path(t.take());
}

Path makeCircle(const CircleParams& p) {
  if (!(p.radius > 0.0)) throw std::invalid_argument("radius must be > 0");
  const double a0 = p.start_angle * kDeg;
  const Vec2 start = p.center + p.radius * Vec2(std::cos(a0), std::sin(a0));
  const double sign = p.clockwise ? -1.0 : 1.0;
  Turtle t(start, a0 + sign * std::numbers::pi / 2);
  t.arc(sign * 2.0 * std::numbers::pi, p.radius, p.spacing);
  return Path(repeatLaps(t.take(), p.laps));
}

Path makeLemniscate(const LemniscateParams& p) {
  if (!(p.a > 0.0) || !(p.spacing > 0.0)) throw std::invalid_argument("a and spacing must be > 0");
  // Arc length by a fine polyline in t (the curve has no closed-form length parametrisation),
  // then points every `spacing` along it; the last point closes the lap on the first.
  const double rot = p.rotation * kDeg;
  const auto at = [&](double t) {
    const double s = std::sin(t), c = std::cos(t), d = 1.0 + s * s;
    const Vec2 q(p.a * c / d, p.a * s * c / d);
    return Vec2(p.center.x() + std::cos(rot) * q.x() - std::sin(rot) * q.y(),
                p.center.y() + std::sin(rot) * q.x() + std::cos(rot) * q.y());
  };
  constexpr int kFine = 20000;
  const double t0 = std::numbers::pi / 2;
  std::vector<Vec2> lap{at(t0)};
  double along = 0.0, next = p.spacing;
  Vec2 prev = lap.front();
  for (int k = 1; k <= kFine; ++k) {
    const Vec2 q = at(t0 - 2.0 * std::numbers::pi * k / kFine);
    const double step = (q - prev).norm();
    while (along + step >= next && step > 0.0) {
      lap.push_back(prev + (next - along) / step * (q - prev));
      next += p.spacing;
    }
    along += step;
    prev = q;
  }
  if ((lap.back() - lap.front()).norm() > 1e-9 * p.a) lap.push_back(lap.front());
  return Path(repeatLaps(std::move(lap), p.laps));
}

Path makeRectangle(const RectangleParams& p) {
  if (!(p.width > 0.0) || !(p.height > 0.0)) throw std::invalid_argument("sides must be > 0");
  std::vector<Vec2> pts;
  const Vec2 corners[4] = {p.corner, p.corner + Vec2(p.width, 0),
                           p.corner + Vec2(p.width, p.height), p.corner + Vec2(0, p.height)};
  pts.push_back(p.corner);
  for (int lap = 0; lap < p.laps; ++lap) {
    for (int side = 0; side < 4; ++side) {
      const Vec2 a = corners[side], b = corners[(side + 1) % 4];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / p.spacing - 1e-9)));
      for (int k = 1; k <= n; ++k) pts.push_back(a + (static_cast<double>(k) / n) * (b - a));
    }
  }
  return Path(std::move(pts));
}

Path loadPathCsv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file, 0, "", "cannot open path file");
  std::vector<Vec2> pts;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double x, y;
    if (!(row >> x >> y)) {
      if (pts.empty() && lineno == 1) continue;  // a header row
      throw ConfigError(file, lineno, "", "expected 'x,y' (two numbers)");
    }
    if (!std::isfinite(x) || !std::isfinite(y))
      throw ConfigError(file, lineno, "", "coordinates must be finite");
    pts.emplace_back(x, y);
  }
  if (pts.size() < 2) throw ConfigError(file, lineno, "", "a path needs at least two points");
  return Path(std::move(pts));
}

}  // namespace formsim
