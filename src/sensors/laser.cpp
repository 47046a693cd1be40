#include "sensors/laser.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/coarse_atan2.hpp"

namespace formsim {

const Schema<LaserParams>& LaserParams::schema() {
  using L = LaserParams;
  static const Schema<L> s =
      Schema<L>()
          .number("fov", &L::fov, "rad", Range::above(0.0, 2.0 * std::numbers::pi),
                  "field of view (270 deg, SICK LMS1xx)")
          .integer("beams", &L::beams, Range::closed(2, 100000), "beams across the field of view")
          .number("range_min", &L::range_min, "m", Range::closed(0.0, 1e4),
                  "minimum range; closer returns read range_min")
          .number("range_max", &L::range_max, "m", Range::above(0.0, 1e4),
                  "maximum range; no return reads range_max")
          .integer("every", &L::every, Range::closed(1, 1000000), "scan every k physics ticks")
          .pose("mount", &L::mount, "m, m, rad", Range::closed(-100.0, 100.0),
                "sensor pose in the robot frame [x, y, yaw]")
          .number("noise_sigma", &L::noise_sigma, "m", Range::closed(0.0, 100.0),
                  "Gaussian range noise standard deviation")
          .number("dropout_prob", &L::dropout_prob, "", Range::closed(0.0, 1.0),
                  "probability of a max-range reading")
          .number("short_prob", &L::short_prob, "", Range::closed(0.0, 1.0),
                  "probability of a short U[range_min, r] reading");
  return s;
}

void LaserParams::validate(const ParamSet& p) const {
  if (!(fov > 0.0 && fov <= 2.0 * std::numbers::pi))
    throw p.error("fov", "must be in (0, 2 pi] rad");
  if (beams < 2) throw p.error("beams", "must be at least 2");
  if (!(range_min >= 0.0)) throw p.error("range_min", "must be >= 0 m");
  if (!(range_max > range_min)) throw p.error("range_max", "must be > range_min");
  if (every < 1) throw p.error("every", "must be >= 1 tick");
  if (!(noise_sigma >= 0.0)) throw p.error("noise_sigma", "must be >= 0 m");
  if (!(dropout_prob >= 0.0 && dropout_prob <= 1.0))
    throw p.error("dropout_prob", "must be a probability in [0, 1]");
  if (!(short_prob >= 0.0 && short_prob <= 1.0))
    throw p.error("short_prob", "must be a probability in [0, 1]");
  if (dropout_prob + short_prob > 1.0)
    throw p.error("short_prob", "dropout_prob + short_prob must not exceed 1");
}

std::vector<ParamSpec> laserParamSpecs() { return LaserParams::schema().specs(); }

LaserParams readLaserParams(const ParamSet& p) { return LaserParams::schema().from(p); }

SeenBody SeenBody::of(const Footprint& f) {
  SeenBody b;
  b.centre = f.pose.position();
  b.c = std::cos(f.pose.theta);
  b.s = std::sin(f.pose.theta);
  b.half_length = 0.5 * f.length;
  b.half_width = 0.5 * f.width;
  b.radius2 = 0.25 * (f.length * f.length + f.width * f.width);
  b.radius = std::sqrt(b.radius2);
  return b;
}

namespace {
// A body as seen from one ray origin: the origin in the body's frame and the body's centre
// relative to the origin.
struct BoxFrame {
  double c, s;     // cos, sin of the box heading
  double o[2];     // ray origin in the box frame
  double half[2];  // half length, half width
  Vec2 rel;        // box centre - origin (world)
  double rel2;     // |rel|^2
  double radius2;  // bounding circle radius^2 (half diagonal)
};

// `rel` is box.centre - origin and rel2 its squared norm, which a caller may have at hand.
BoxFrame boxFrame(const Vec2& origin, const SeenBody& box, const Vec2& rel, double rel2) {
  BoxFrame f;
  f.c = box.c;
  f.s = box.s;
  const double rx = origin.x() - box.centre.x(), ry = origin.y() - box.centre.y();
  f.o[0] = f.c * rx + f.s * ry;
  f.o[1] = -f.s * rx + f.c * ry;
  f.half[0] = box.half_length;
  f.half[1] = box.half_width;
  f.rel = rel;
  f.rel2 = rel2;
  f.radius2 = box.radius2;
  return f;
}

BoxFrame boxFrame(const Vec2& origin, const SeenBody& box) {
  const Vec2 rel = box.centre - origin;
  return boxFrame(origin, box, rel, rel.squaredNorm());
}

inline double rayBoxDistance(const BoxFrame& f, double dx, double dy) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Slab test in the box frame: the ray is inside the box for t in [t0, t1] on both axes.
  const double d[2] = {f.c * dx + f.s * dy, -f.s * dx + f.c * dy};
  double lo[2], hi[2];  // each slab's entry and exit
#if defined(__SSE2__)
  if (d[0] != 0.0 && d[1] != 0.0) {
    // Both slabs at once: the same quotients, and min/max that pick as the selects below.
    const __m128d dd = _mm_loadu_pd(d), o = _mm_loadu_pd(f.o), h = _mm_loadu_pd(f.half);
    const __m128d a = _mm_div_pd(_mm_sub_pd(_mm_xor_pd(h, _mm_set1_pd(-0.0)), o), dd);
    const __m128d b = _mm_div_pd(_mm_sub_pd(h, o), dd);
    _mm_storeu_pd(lo, _mm_min_pd(b, a));  // a > b ? b : a
    _mm_storeu_pd(hi, _mm_max_pd(a, b));  // a > b ? a : b
  } else
#endif
  {
    for (int i = 0; i < 2; ++i) {
      if (d[i] == 0.0) {
        if (std::abs(f.o[i]) > f.half[i]) return kInf;
        lo[i] = -kInf;
        hi[i] = kInf;
        continue;
      }
      const double a = (-f.half[i] - f.o[i]) / d[i], b = (f.half[i] - f.o[i]) / d[i];
      // Selects, not a swap: which slab end comes first is a coin toss that a branch mispredicts.
      const bool swapped = a > b;
      lo[i] = swapped ? b : a;
      hi[i] = swapped ? a : b;
    }
  }
  const double t0 = std::max(std::max(-kInf, lo[0]), lo[1]);
  const double t1 = std::min(std::min(kInf, hi[0]), hi[1]);
  // t0 < 0 means the origin is inside (or the box is behind): a sensor inside a body sees
  // nothing of it.
#if defined(__SSE2__)
  // Selected by masks, not branched on: whether a beam near a box hits it is a coin toss.
  const __m128d a = _mm_set_sd(t0), b = _mm_set_sd(t1);
  const __m128d miss = _mm_or_pd(_mm_cmpgt_sd(a, b), _mm_cmplt_sd(a, _mm_setzero_pd()));
  return _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(miss, _mm_set_sd(kInf)), _mm_andnot_pd(miss, a)));
#else
  if (t0 > t1 || t0 < 0.0) return kInf;
  return t0;
#endif
}

}  // namespace

double rayFootprintDistance(const Vec2& origin, const Vec2& dir, const Footprint& box) {
  return rayBoxDistance(boxFrame(origin, SeenBody::of(box)), dir.x(), dir.y());
}

LaserScanner::LaserScanner(const LaserParams& params, const OccupancyMap& map, std::uint64_t seed)
    : LaserScanner(params, std::make_shared<const GridRayCaster>(map), seed) {}

LaserScanner::LaserScanner(const LaserParams& params, std::shared_ptr<const GridRayCaster> caster,
                           std::uint64_t seed)
    : params_(params), caster_(std::move(caster)), seed_(seed), rng_(seed) {
  const int n = params_.beams;
  cos_.resize(n);
  sin_.resize(n);
  dir_x_.resize(n + kBeamMaskPadding);  // zero directions past the last beam, for beamMask
  dir_y_.resize(n + kBeamMaskPadding);
  const double inc = params_.fov / (n - 1);
  for (int i = 0; i < n; ++i) {
    const double a = -0.5 * params_.fov + i * inc;
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
}

double LaserScanner::trueRange(const Pose2& sensor, double beam_angle,
                               std::span<const Footprint> others) const {
  const double a = sensor.theta + beam_angle;
  double r = caster_->cast(sensor.position(), a, params_.range_max);
  const Vec2 dir{std::cos(a), std::sin(a)};
  for (const Footprint& f : others)
    r = std::min(r, rayFootprintDistance(sensor.position(), dir, f));
  return r;
}

LaserScan LaserScanner::scan(const Pose2& robot, std::span<const Footprint> others) {
  std::vector<SeenBody> bodies;
  bodies.reserve(others.size());
  for (const Footprint& f : others) bodies.push_back(SeenBody::of(f));
  LaserScan s;
  scan(robot, bodies, s);
  return s;
}

void LaserScanner::scan(const Pose2& robot, std::span<const SeenBody> others, LaserScan& out,
                        std::span<const std::uint8_t> read) {
  const std::span<const SeenBody> run[1] = {others};
  scanAmong(robot, SeenBodies{run}, out, read);
}

void LaserScanner::scanAmong(const Pose2& robot, const SeenBodies& others, LaserScan& out,
                             std::span<const std::uint8_t> read) {
  rng_.reseed(mix64(seed_ ^ mix64(scans_++)));
  const LaserParams& p = params_;
  const int n = p.beams;
  out.angle_min = -0.5 * p.fov;
  out.angle_increment = p.fov / (n - 1);
  out.range_min = p.range_min;
  out.range_max = p.range_max;
  out.ranges.resize(n);

  // Sensor pose in the world: robot pose composed with the mount.
  const Vec2 s = robot.position() + rotate(p.mount.position(), robot.theta);
  const double heading = robot.theta + p.mount.theta;
  const double cw = std::cos(heading), sw = std::sin(heading);
  // The same heading in the grid's frame, for the grid caster.
  const Vec2 sm = caster_->toMap(s);
  const double cm = std::cos(heading - caster_->mapYaw()),
               smn = std::sin(heading - caster_->mapYaw());

  // Beams nobody reads are skipped when each of them is known to return: they then stand at
  // range_min, which draws their noise as any return does, and read NaN at the end.
  const bool skip_unread =
      static_cast<int>(read.size()) == n && caster_->hitBound(sm.x(), sm.y()) < p.range_max;
  const auto wanted = [&](int i) { return !skip_unread || read[i] != 0; };

  // Grid ranges first (beam direction = heading rotated by the beam angle: angle-sum
  // identities on the per-scanner table, no trig per beam).
  for (int i = 0; i < n; ++i) {
    if (!wanted(i)) {
      out.ranges[i] = p.range_min;
      continue;
    }
    const double dmx = cm * cos_[i] - smn * sin_[i], dmy = smn * cos_[i] + cm * sin_[i];
    out.ranges[i] = caster_->castMap(sm.x(), sm.y(), dmx, dmy, p.range_max);
  }
  if (!others.runs.empty())
    castRobots(s, cw, sw, others, out, skip_unread ? read : decltype(read){});
  for (int i = 0; i < n; ++i) {
    double r = out.ranges[i];
    // Failure modes, drawn in a fixed order from one uniform: dropout (no return), else a short
    // reading uniform in [range_min, r] (a beam without return is short of range_max), else the
    // true range with Gaussian noise.
    bool hit = r < p.range_max;
    if (p.dropout_prob > 0.0 || p.short_prob > 0.0) {
      const double u = rng_.uniform();
      if (u < p.dropout_prob) {
        out.ranges[i] = p.range_max;
        continue;
      }
      if (u < p.dropout_prob + p.short_prob) {
        out.ranges[i] = rng_.uniform(p.range_min, std::max(r, p.range_min));
        continue;
      }
    }
    if (hit && p.noise_sigma > 0.0) r += rng_.normal(0.0, p.noise_sigma);
    out.ranges[i] = hit ? std::clamp(r, p.range_min, p.range_max) : p.range_max;
  }
  if (skip_unread)
    for (int i = 0; i < n; ++i)
      if (!read[i]) out.ranges[i] = std::numeric_limits<double>::quiet_NaN();
}

// Other robots: the nearer hit wins. A beam is tested against a box (the slab test) only where
// it passes within the box's bounding circle. That skips only boxes the beam cannot hit, so
// the ranges are those of testing every beam against every box, bit for bit.
//
// A ray from outside a circle of radius r at distance d passes within it iff its direction
// makes an angle of at most asin(r / d) with the centre's bearing: iff the centre's projection
// on it, `along`, is at least the tangent length sqrt(d^2 - r^2). The threshold is lowered by a
// relative kTangentSlack, far above the rounding of `along`, so that no beam is dropped that
// the exact test would keep. A scanner of up to kMaskedUpTo beams projects on all of them at
// once (beamMask). In a larger one the beams that pass are neighbours (cyclically: the field
// of view may close the ring), so a box costs a few projections, not one per beam: a window
// around the beam nearest the centre's coarse bearing (wide enough for coarseAtan2's error in
// beams), then outwards while beams pass.
//
// The work goes in passes over a chunk of bodies. The cull writes every candidate and advances
// over those in reach, without a branch on each (in a crowd, a coin toss). For a scanner of up
// to kMaskedUpTo beams, the masks then list the (body, beam) pairs, and the slab tests take
// them in that order: body by body, as testing each body in turn would.
void LaserScanner::castRobots(const Vec2& s, double cw, double sw, const SeenBodies& others,
                              LaserScan& out, std::span<const std::uint8_t> read) {
  const int n = params_.beams;
  for (int i = 0; i < n; ++i) {
    dir_x_[i] = cw * cos_[i] - sw * sin_[i];
    dir_y_[i] = sw * cos_[i] + cw * sin_[i];
  }
  const double range_max = params_.range_max;
  InReach kept[kChunk];
  int m = 0;
  for (const std::span<const SeenBody> run : others.runs)
    for (const SeenBody& other : run) {
      // A body farther than range_max + its radius (widened far above rounding) has no point
      // nearer than range_max, which no beam's range exceeds.
      const Vec2 rel = other.centre - s;
      const double rel2 = rel.squaredNorm();
      const double cull = (range_max + other.radius) * (1.0 + 1e-9) + 1e-9;
      kept[m] = {&other, rel.x(), rel.y(), rel2};
      m += static_cast<int>(!(rel2 > cull * cull) & (&other != others.self));
      if (m == kChunk) {
        castInReach(s, cw, sw, {kept, kChunk}, out, read);
        m = 0;
      }
    }
  if (m > 0) castInReach(s, cw, sw, {kept, static_cast<std::size_t>(m)}, out, read);
}

void LaserScanner::castInReach(const Vec2& s, double cw, double sw, std::span<const InReach> bodies,
                               LaserScan& out, std::span<const std::uint8_t> read) const {
  const int n = params_.beams;
  double* const ranges = out.ranges.data();
  const bool skips_unread = !read.empty();
  const auto misses = [&](const BoxFrame& f, int i) {
    const double along = f.rel.x() * dir_x_[i] + f.rel.y() * dir_y_[i];
    // The ray passes farther from the box centre than its half diagonal, or the box is behind
    // the sensor beyond that radius.
    return along * along < f.rel2 - f.radius2 &&
           (along < 0.0 || f.rel2 - along * along > f.radius2);
  };
  const auto test = [&](const BoxFrame& f, int i) {
    if ((skips_unread && !read[i]) || misses(f, i)) return;
    ranges[i] = std::min(ranges[i], rayBoxDistance(f, dir_x_[i], dir_y_[i]));
  };
  if (n <= kMaskedUpTo) {
    // The beams a scan may lower, and each body's (body, beam) pairs to test.
    std::uint64_t lowerable = n == 64 ? ~0ull : (1ull << n) - 1;
    if (skips_unread)
      for (int i = 0; i < n; ++i)
        if (!read[i]) lowerable &= ~(1ull << i);
    BoxFrame frames[kChunk];
    struct Pair {
      std::uint8_t body, beam;
    };
    Pair pairs[kChunk * kMaskedUpTo + 1];
    std::size_t count = 0;
    for (std::size_t j = 0; j < bodies.size(); ++j) {
      const InReach& b = bodies[j];
      frames[j] = boxFrame(s, *b.body, {b.rx, b.ry}, b.rel2);
      std::uint64_t near = lowerable;  // where the sensor is within the circle: any beam
      if (!(b.rel2 <= b.body->radius2))
        near &= beamMask(dir_x_.data(), dir_y_.data(), n, b.rx, b.ry,
                         std::sqrt(b.rel2 - b.body->radius2) * (1.0 - kTangentSlack));
      // The first kPairsUnrolled pairs are written whether or not there are that many (each
      // written over by the next where there is not): their count decides no branch.
      const auto body = static_cast<std::uint8_t>(j);
      for (int w = 0; w < kPairsUnrolled; ++w, near &= near - 1) {
        pairs[count] = {body, static_cast<std::uint8_t>(std::countr_zero(near))};
        count += near != 0;
      }
      for (; near != 0; near &= near - 1)
        pairs[count++] = {body, static_cast<std::uint8_t>(std::countr_zero(near))};
    }
    for (std::size_t q = 0; q < count; ++q) {
      const BoxFrame& f = frames[pairs[q].body];
      const int i = pairs[q].beam;
      if (misses(f, i)) continue;
      ranges[i] = std::min(ranges[i], rayBoxDistance(f, dir_x_[i], dir_y_[i]));
    }
    return;
  }
  const double fov = params_.fov, two_pi = 2.0 * std::numbers::pi;
  const double per_beam = 1.0 / out.angle_increment;
  // Beams either side of the guess: coarseAtan2's error in beams, and one for the rounding.
  const int reach = 1 + static_cast<int>(std::ceil(kCoarseAtan2Error * per_beam));
  const int window = 2 * reach + 1;
  const auto next = [n](int i) { return i + 1 == n ? 0 : i + 1; };
  const auto prev = [n](int i) { return i == 0 ? n - 1 : i - 1; };
  for (const InReach& b : bodies) {
    const BoxFrame f = boxFrame(s, *b.body, {b.rx, b.ry}, b.rel2);
    if (f.rel2 <= f.radius2) {  // the sensor is within the circle: any beam may hit
      for (int i = 0; i < n; ++i) test(f, i);
      continue;
    }
    const double rx = b.rx, ry = b.ry;
    const double threshold = std::sqrt(f.rel2 - f.radius2) * (1.0 - kTangentSlack);
    const auto passes = [&](int i) { return rx * dir_x_[i] + ry * dir_y_[i] >= threshold; };
    // The beam nearest the bearing, as an offset from the first beam in [0, 2 pi); in the gap
    // behind a field of view short of the ring, the nearer end.
    double offset = coarseAtan2(-sw * rx + cw * ry, cw * rx + sw * ry) - out.angle_min;
    if (offset < 0.0) offset += two_pi;
    int k;
    if (offset <= fov)
      k = std::min(n - 1, static_cast<int>(offset * per_beam + 0.5));
    else
      k = offset - fov < two_pi - offset ? n - 1 : 0;
    // The nearest beam is within `reach` beams of k (coarseAtan2's error, and the choice of an
    // end in the gap); the beams that pass, if any, are a run through it. All the beams of
    // that window are tried, then the run followed out of either end of it.
    if (window >= n) {
      for (int i = 0; i < n; ++i)
        if (passes(i)) test(f, i);
      continue;
    }
    int lo = k - reach;
    if (lo < 0) lo += n;
    int i = lo;
    bool first_in = false, last_in = false;
    for (int w = 0; w < window; ++w, i = next(i)) {
      last_in = passes(i);
      if (w == 0) first_in = last_in;
      if (last_in) test(f, i);
    }
    int tried = window;
    for (; last_in && tried < n; i = next(i), ++tried)
      if ((last_in = passes(i))) test(f, i);
    for (i = prev(lo); first_in && tried < n; i = prev(i), ++tried)
      if ((first_in = passes(i))) test(f, i);
  }
}

}  // namespace formsim
