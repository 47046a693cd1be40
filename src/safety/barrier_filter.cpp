#include "safety/barrier_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formsim {

const Schema<BarrierFilterParams>& BarrierFilterParams::schema() {
  using P = BarrierFilterParams;
  static const Schema<P> s =
      Schema<P>()
          .choice("type", &P::type, {"barrier"},
                  "the filter: barrier certificates (Wang, Ames & Egerstedt 2017)")
          .required()
          .number("safe_distance", &P::safe_distance, "m", Range::above(0.0, 100.0),
                  "D_s: least distance between two robots' look-ahead points")
          .number("gamma", &P::gamma, "", Range::above(0.0, 1e6),
                  "gain of the class-K term gamma alpha(h) (cubic: 1/(m^4 s), linear: 1/s)")
          .choice("class_k", &P::class_k, {"cubic", "linear"},
                  "alpha(h): cubic h^3 (the Robotarium's) or linear h")
          .number("look_ahead", &P::look_ahead, "m", Range::above(0.0, 10.0),
                  "l: the controlled point's distance ahead of the axle")
          .number("range", &P::range, "m", Range::above(0.0, 1e4),
                  "neighbours whose point is farther are not constrained")
          .number("neighbour_timeout", &P::neighbour_timeout, "s", Range::above(0.0, 3600.0),
                  "an announcement older than this is forgotten")
          .boolean("predict", &P::predict,
                   "carry each announcement forward along its announced command over its age")
          .integer("announce_every", &P::announce_every, Range::closed(1, 1000000),
                   "ticks between two announcements of this robot's pose")
          .boolean("use_laser", &P::use_laser, "the laser's returns are static obstacles")
          .number("laser_range", &P::laser_range, "m", Range::above(0.0, 100.0),
                  "returns nearer than this are obstacles")
          .number("obstacle_distance", &P::obstacle_distance, "m", Range::above(0.0, 100.0),
                  "D_o: least distance between the look-ahead point and a laser return")
          .integer("laser_sectors", &P::laser_sectors, Range::closed(1, 360),
                   "the nearest return of each of this many equal sectors of the scan is kept")
          .number("max_reverse", &P::max_reverse, "m/s", Range::closed(0.0, 100.0),
                  "fastest backward speed of the filtered command (100: no limit)");
  return s;
}

void BarrierFilterParams::validate(const ParamSet& at) const {
  if (range < safe_distance) throw at.error("range", "must be at least safe_distance");
}

BarrierFilter::BarrierFilter(const BarrierFilterParams& params, const FilterLimits& limits,
                             std::size_t robots, double dt)
    : params_(params),
      limits_(limits),
      dt_(dt),
      timeout_ticks_(static_cast<std::uint64_t>(std::llround(params.neighbour_timeout / dt))),
      cubic_(params.class_k == "cubic"),
      neighbours_(robots),
      sector_best_(static_cast<std::size_t>(params.laser_sectors)) {
  const Eigen::Index capacity =
      static_cast<Eigen::Index>(5 + robots + static_cast<std::size_t>(params.laser_sectors));
  A_.resize(capacity, 2);
  b_.resize(capacity);
  solver_.reserve(2, capacity);
}

MessageData BarrierFilter::announcement(const Pose2& estimate, const Twist& cmd) const {
  return {estimate.x, estimate.y, estimate.theta, cmd.v, cmd.omega, params_.look_ahead};
}

void BarrierFilter::hear(std::size_t from, const MessageData& data, std::uint64_t sent_tick) {
  if (from >= neighbours_.size() || data.size() < 6) return;
  Neighbour& n = neighbours_[from];
  if (n.known && sent_tick < n.sent_tick) return;  // jitter reorders; keep the newest
  n.known = true;
  n.sent_tick = sent_tick;
  n.pose = {data[0], data[1], data[2]};
  n.cmd = {data[3], data[4]};
  n.look_ahead = data[5];
}

namespace {

// The pose after driving (v, omega) for tau seconds: the exact arc.
Pose2 alongArc(const Pose2& p, const Twist& c, double tau) {
  const double turn = c.omega * tau;
  const double half = 0.5 * turn;
  const double chord = std::abs(half) < 1e-9 ? c.v * tau : c.v * tau * std::sin(half) / half;
  return {p.x + chord * std::cos(p.theta + half), p.y + chord * std::sin(p.theta + half),
          p.theta + turn};
}

Vec2 pointAhead(const Pose2& p, double l) {
  return {p.x + l * std::cos(p.theta), p.y + l * std::sin(p.theta)};
}

}  // namespace

// Row -2 e' J [v, omega]' <= share * gamma * alpha(h).
void BarrierFilter::addRow(const Vec2& e, double h, double share) {
  const double l = params_.look_ahead;
  A_(rows_, 0) = -2.0 * (e.x() * jc_ + e.y() * js_);
  A_(rows_, 1) = -2.0 * l * (-e.x() * js_ + e.y() * jc_);
  const double alpha = cubic_ ? h * h * h : h;
  b_(rows_) = share * params_.gamma * alpha;
  ++rows_;
}

FilterOutcome BarrierFilter::filter(const Pose2& estimate, const Twist& nominal, std::uint64_t tick,
                                    const LaserScan* scan, const Pose2& mount) {
  FilterOutcome out;
  out.cmd = nominal;
  rows_ = 0;
  jc_ = std::cos(estimate.theta);
  js_ = std::sin(estimate.theta);
  const Vec2 p = pointAhead(estimate, params_.look_ahead);
  const double ds2 = params_.safe_distance * params_.safe_distance;
  const double range2 = params_.range * params_.range;
  for (Neighbour& n : neighbours_) {
    if (!n.known) continue;
    const std::uint64_t age = tick - std::min(tick, n.sent_tick);
    if (age > timeout_ticks_) {
      n.known = false;
      continue;
    }
    const Pose2 at =
        params_.predict ? alongArc(n.pose, n.cmd, static_cast<double>(age) * dt_) : n.pose;
    const Vec2 e = p - pointAhead(at, n.look_ahead);
    const double d2 = e.squaredNorm();
    if (d2 > range2) continue;
    addRow(e, d2 - ds2, 0.5);
    ++out.neighbours;
  }
  if (params_.use_laser && scan != nullptr && !scan->ranges.empty()) {
    // The nearest return per sector bounds the rows while keeping every side covered.
    std::fill(sector_best_.begin(), sector_best_.end(), std::numeric_limits<double>::infinity());
    const std::size_t beams = scan->ranges.size();
    const std::size_t sectors = sector_best_.size();
    for (std::size_t i = 0; i < beams; ++i) {
      const double r = scan->ranges[i];
      if (!(r < params_.laser_range) || r >= scan->range_max || r < scan->range_min) continue;
      double& best = sector_best_[i * sectors / beams];
      best = std::min(best, r);
    }
    const double do2 = params_.obstacle_distance * params_.obstacle_distance;
    for (std::size_t s = 0; s < sectors; ++s) {
      if (!std::isfinite(sector_best_[s])) continue;
      // The sector's nearest beam, found again (the sector is short) for its angle; beam i is
      // in sector floor(i * sectors / beams), so the sector's first is ceil(s * beams / sectors).
      for (std::size_t i = (s * beams + sectors - 1) / sectors;
           i < beams && i * sectors / beams == s; ++i) {
        if (scan->ranges[i] != sector_best_[s]) continue;
        const double a = scan->angle(i);
        const double r = scan->ranges[i];
        const Vec2 in_robot =
            mount.position() + Vec2(r * std::cos(mount.theta + a), r * std::sin(mount.theta + a));
        const Vec2 o = estimate.position() + Vec2(jc_ * in_robot.x() - js_ * in_robot.y(),
                                                  js_ * in_robot.x() + jc_ * in_robot.y());
        const Vec2 e = p - o;
        addRow(e, e.squaredNorm() - do2, 1.0);
        ++out.obstacles;
        break;
      }
    }
  }
  const bool reverse_ok = nominal.v >= -params_.max_reverse;
  if (rows_ == 0 && reverse_ok) return out;
  // A nominal command inside every barrier passes unchanged.
  bool safe = reverse_ok;
  for (int i = 0; i < rows_ && safe; ++i)
    safe = A_(i, 0) * nominal.v + A_(i, 1) * nominal.omega <= b_(i);
  if (safe) return out;
  // The wheels' limits: |v + omega b/2| <= w and |v - omega b/2| <= w.
  const double w = limits_.wheel_speed, hb = limits_.half_wheelbase;
  const double wheel_rows[4][2] = {{1.0, hb}, {-1.0, -hb}, {1.0, -hb}, {-1.0, hb}};
  for (const auto& row : wheel_rows) {
    A_(rows_, 0) = row[0];
    A_(rows_, 1) = row[1];
    b_(rows_) = w;
    ++rows_;
  }
  if (params_.max_reverse < w) {  // -v <= max_reverse
    A_(rows_, 0) = -1.0;
    A_(rows_, 1) = 0.0;
    b_(rows_) = params_.max_reverse;
    ++rows_;
  }
  const double l2 = params_.look_ahead * params_.look_ahead;
  const Eigen::Matrix2d H = (Eigen::Matrix2d() << 1.0, 0.0, 0.0, l2).finished();
  const Eigen::Vector2d g(-nominal.v, -l2 * nominal.omega);
  const QpResult res = solver_.solve(H, g, A_.topRows(rows_), b_.head(rows_));
  if (res.status != QpResult::Status::kOptimal) {
    out.cmd = {};
    out.state = FilterOutcome::State::kBraked;
    return out;
  }
  out.cmd = {solver_.x()(0), solver_.x()(1)};
  out.state = FilterOutcome::State::kModified;
  return out;
}

}  // namespace formsim
