#include "control/formation_peers.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace formsim {

Pose2 driveArc(const Pose2& p, double v, double omega, double dt) {
  const double turn = omega * dt;
  if (std::abs(turn) < 1e-9)
    return {p.x + v * dt * std::cos(p.theta), p.y + v * dt * std::sin(p.theta), p.theta};
  const double r = v / omega;
  return {p.x + r * (std::sin(p.theta + turn) - std::sin(p.theta)),
          p.y - r * (std::cos(p.theta + turn) - std::cos(p.theta)), wrapAngle(p.theta + turn)};
}

void PeerTracker::receive(const Pose2& pose, std::uint64_t sent_tick, double tick_period) {
  if (has_pose_ && sent_tick <= sent_tick_) return;  // older than what we have: jitter
  if (has_pose_) {
    const double dt = static_cast<double>(sent_tick - sent_tick_) * tick_period;
    const double turn = wrapAngle(pose.theta - pose_.theta);
    // The chord of an arc points along the mean heading; its length is the arc's to second
    // order in the turn, which at 10 Hz is a few hundredths of a radian.
    const Vec2 chord = pose.position() - pose_.position();
    const double mid = pose_.theta + 0.5 * turn;
    v_ = chord.dot(Vec2(std::cos(mid), std::sin(mid))) / dt;
    omega_ = turn / dt;
  }
  pose_ = pose;
  sent_tick_ = sent_tick;
  has_pose_ = true;
}

PeerMotion PeerTracker::motion(std::uint64_t now, double tick_period, bool extrapolate) const {
  PeerMotion m{pose_, v_, omega_};
  if (extrapolate && now > sent_tick_)
    m.pose = driveArc(pose_, v_, omega_, static_cast<double>(now - sent_tick_) * tick_period);
  return m;
}

const Schema<FormationCommonParams>& FormationCommonParams::schema() {
  using F = FormationCommonParams;
  static const Schema<F> s =
      Schema<F>()
          .number("max_speed", &F::max_speed, "m/s", Range::above(0.0, 10.0),
                  "|v| is clipped to this (within the body's limit)")
          .number("max_turn_rate", &F::max_turn_rate, "rad/s", Range::above(0.0, 100.0),
                  "|omega| is clipped to this (within the body's limit)")
          .boolean("extrapolate", &F::extrapolate,
                   "move a peer's broadcast pose on to now at its estimated velocity (undoes the "
                   "link's latency)")
          .number("band", &F::band, "m", Range::above(0.0, 100.0),
                  "formation error counted as in formation (metrics)")
          .include(&F::announce, AnnouncerParams::schema());
  return s;
}

void FormationCommonParams::checkLimits(const ParamSet& at,
                                        const ControllerContext& context) const {
  if (max_speed > context.limits.max_speed)
    throw at.error("max_speed", "must stay within the robot's " +
                                    formatNumber(context.limits.max_speed) + " m/s");
  if (max_turn_rate > context.limits.max_angular_speed)
    throw at.error("max_turn_rate", "must stay within the robot's " +
                                        formatNumber(context.limits.max_angular_speed) + " rad/s");
}

std::vector<std::string> robotNames(const ParamSet& params, const std::string& key,
                                    const ControllerContext& context, bool allow_empty) {
  std::string text = params.text(key);
  std::replace(text.begin(), text.end(), ',', ' ');
  std::istringstream in(text);
  std::vector<std::string> names;
  for (std::string name; in >> name;) {
    if (name == context.robot)
      throw params.error(key, "robot '" + name + "' cannot be its own neighbour");
    if (context.robot_exists && !context.robot_exists(name))
      throw params.error(key, "no robot named '" + name + "' in the scenario");
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw params.error(key, "robot '" + name + "' is named twice");
    names.push_back(name);
  }
  if (names.empty() && !allow_empty) throw params.error(key, "names no robot");
  return names;
}

void FormationController::configureCommon(const FormationCommonParams& p, const ParamSet& params,
                                          const ControllerContext& context,
                                          std::vector<std::string> listens) {
  p.checkLimits(params, context);
  robot_ = context.robot;
  leader_ = context.leader;
  tick_period_ = context.tick_period;
  max_speed_ = p.max_speed;
  max_turn_rate_ = p.max_turn_rate;
  extrapolate_ = p.extrapolate;
  band_ = p.band;
  position_every_ = std::max(1L, std::lround(p.announce.position_period / context.period));
  // The leader's link exists already; a listened robot that is the leader needs no second one.
  std::erase(listens, leader_);
  listens_ = std::move(listens);
  peers_.clear();
  if (!leader_.empty()) peers_.emplace_back(leader_, PeerTracker{});
  for (const std::string& n : listens_) peers_.emplace_back(n, PeerTracker{});
}

void FormationController::reset(const Pose2& /*start*/) {
  for (auto& [name, t] : peers_) t.reset();
  steps_ = 0;
  finish_received_ = false;
  finished_ = false;
}

const PeerTracker* FormationController::peer(const std::string& name) const {
  for (const auto& [n, t] : peers_)
    if (n == name) return &t;
  return nullptr;
}

void FormationController::compute(const Observation& obs, ControlOutput& out) {
  for (const Message& m : obs.inbox) {
    if (m.topic == kTopicPosition && m.data.size() >= 3) {
      for (auto& [name, t] : peers_)
        if (name == m.from) t.receive({m.data[0], m.data[1], m.data[2]}, m.sent_tick, tick_period_);
    } else if (m.topic == kTopicFinish) {
      if (m.from == leader_) finish_received_ = true;
    } else {
      receive(m);
    }
  }
  const std::optional<Twist> cmd = command(obs, out);
  out.cmd = cmd ? saturate(*cmd, max_speed_, max_turn_rate_) : Twist{};
  // Done once the leader has finished and this robot has come to rest in its place.
  constexpr double kRestSpeed = 0.01, kRestTurn = 0.05;
  if (finish_received_ && std::abs(out.cmd.v) < kRestSpeed && std::abs(out.cmd.omega) < kRestTurn)
    finished_ = true;
  if (broadcastStep()) {
    out.outbox.push_back({kTopicPosition, "", 0, 0, {obs.pose.x, obs.pose.y, obs.pose.theta}});
    if (finished_) out.outbox.push_back({kTopicFinish, "", 0, 0, {}});
  }
  ++steps_;
}

}  // namespace formsim
