#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "localization/amcl.hpp"
#include "metrics/formation_metrics.hpp"
#include "metrics/tracking_metrics.hpp"
#include "physics/world.hpp"
#include "robot/odometry.hpp"
#include "sensors/laser.hpp"

namespace formsim {

namespace {

// One robot's mutable state: hardware, belief, controller memory, metrics, records.
struct RobotState {
  const RobotSpec* spec = nullptr;
  int body = -1;
  std::unique_ptr<Controller> controller;
  WheelEncoders encoders;
  Odometry odom;
  WheelSpeeds wheels;  // true wheel speeds, rad/s
  Twist cmd;
  bool waiting = false;
  Pose2 truth, estimate;
  std::vector<Message> inbox;
  std::vector<std::uint64_t> followers;  // robot indices this one sends to
  TrackingMetrics metrics{nullptr};
  std::unique_ptr<FormationMetrics> formation;  // followers only
  int leader = -1;
  double min_separation = std::numeric_limits<double>::infinity();
  Series formation_distance_rec{"formation_distance", 1, {}},
      formation_target_rec{"formation_target", 2, {}};
  // Sensing and localisation beyond odometry.
  std::unique_ptr<LaserScanner> laser;
  LaserScan scan;
  bool scanned = false;  // a scan was taken this tick
  std::unique_ptr<AmclLocalizer> amcl;
  Series particles_rec{"particles", 1, {}}, scan_rec{"scan", 1, {}},
      scan_time_rec{"scan_time", 1, {}};
  std::vector<double> loc_errors;  // position error per tick once converged, for p95
  RunningStats loc_error, heading_error;
  bool loc_converged = false;
  double true_distance = 0.0;
  Series truth_rec{"truth", 3, {}}, odom_rec{"odom", 3, {}}, est_rec{"estimate", 3, {}},
      cmd_rec{"cmd", 2, {}};
};

// Nearest-rank percentile; NaN for no samples.
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void push(Series& s, const Pose2& p) { s.data.insert(s.data.end(), {p.x, p.y, p.theta}); }
void push(Series& s, const Twist& t) { s.data.insert(s.data.end(), {t.v, t.omega}); }

// Static bodies before any robot, in the geometry's order.
void addStaticGeometry(PhysicsWorld& physics, const StaticGeometry& g) {
  for (const WorldSpec::Box& b : g.boxes) physics.addBox(b.center, b.size, b.angle);
  for (const WorldSpec::Wall& w : g.walls) physics.addWall(w.points, w.closed);
  for (const MapRectangle& m : g.map_rectangles) physics.addBox(m.center, m.size, m.angle);
}

const char* localizationName(LocalizationKind k) {
  switch (k) {
    case LocalizationKind::kTruth:
      return "truth";
    case LocalizationKind::kOdometry:
      return "odometry";
    case LocalizationKind::kAmcl:
      return "amcl";
  }
  return "?";
}

}  // namespace

struct Simulation::State {
  const ScenarioSpec& spec;
  PhysicsWorld physics;
  Network network;
  std::vector<RobotState> robots;
  std::vector<std::vector<Message>> inboxes;
  std::vector<double> time;
  std::uint64_t tick = 0;
  std::uint64_t seq = 0;
  bool all_finished = false;
  std::vector<Footprint> footprints;  // scratch

  State(const ScenarioSpec& s, const ControllerRegistry& registry)
      : spec(s), physics(s.dt), network(s.seed) {
    addStaticGeometry(physics, spec.built_world.geometry);
    physics.setRobotCollisions(spec.world.robot_collisions);

    robots.resize(spec.robots.size());
    inboxes.resize(spec.robots.size());
    for (std::size_t i = 0; i < spec.robots.size(); ++i) {
      const RobotSpec& rs = spec.robots[i];
      RobotState& r = robots[i];
      r.spec = &rs;
      r.body = physics.addRobot(rs.start, rs.body.length, rs.body.width, rs.body.mass);
      r.encoders = WheelEncoders(rs.encoders, streamSeed(spec.seed, rs.name, "encoders"));
      r.odom = Odometry(rs.body, rs.encoders.ticks_per_rev, rs.start);
      r.truth = r.estimate = rs.start;
      r.metrics = TrackingMetrics(rs.path ? &*rs.path : nullptr);
      if (rs.laser)
        r.laser = std::make_unique<LaserScanner>(*rs.laser, spec.built_world.sensing.caster,
                                                 streamSeed(spec.seed, rs.name, "laser"));
      if (rs.amcl) {
        r.amcl = std::make_unique<AmclLocalizer>(rs.amcl->params, spec.built_world.sensing,
                                                 streamSeed(spec.seed, rs.name, "amcl"));
        if (rs.amcl->global_localization)
          r.amcl->initializeGlobal();
        else
          r.amcl->initialize(rs.amcl->initial_pose, rs.amcl->initial_cov);
        r.estimate = r.amcl->pose(r.odom.pose());
      }

      const ControllerInfo* info = registry.find(rs.controller_type);
      if (info == nullptr)
        throw std::invalid_argument("unknown controller type '" + rs.controller_type +
                                    "'; valid types: " + registry.typeList());
      r.controller = info->create();
      ControllerContext ctx;
      ctx.robot = rs.name;
      ctx.leader = rs.leader;
      ctx.period = spec.dt * rs.control_every;
      ctx.path = rs.path ? &*rs.path : nullptr;
      r.controller->configure(rs.controller_params, ctx);
      r.controller->reset(r.estimate);
    }
    // Formation links: each leader -> follower edge carries the leader's messages.
    for (std::size_t i = 0; i < spec.robots.size(); ++i) {
      const RobotSpec& rs = spec.robots[i];
      if (rs.leader.empty()) continue;
      const int l = spec.robotIndex(rs.leader);
      robots[i].leader = l;
      if (const auto goal = robots[i].controller->formationGoal()) {
        robots[i].formation = std::make_unique<FormationMetrics>(
            *goal, referencePath(static_cast<int>(i), goal->kind), spec.steady_after);
      }
      LinkParams params = spec.network;
      for (const auto& o : spec.links)
        if (o.from == rs.leader && o.to == rs.name) params = o.params;
      network.addLink(l, static_cast<int>(i), rs.leader, rs.name, params);
    }
  }

  // The path a follower's formation is judged on: its leader's known path, or for along-track
  // chains the first known path up the chain (they all drive the root's track).
  const Path* referencePath(int follower, FormationGoal::Kind kind) const {
    int at = spec.robotIndex(spec.robots[static_cast<std::size_t>(follower)].leader);
    while (at >= 0) {
      const RobotSpec& rs = spec.robots[static_cast<std::size_t>(at)];
      if (rs.path) return &*rs.path;
      if (kind == FormationGoal::Kind::kOffset) return nullptr;
      at = spec.robotIndex(rs.leader);
    }
    return nullptr;
  }

  void step() {
    const double dt = spec.dt;
    // 1 sense: true poses for the lasers, which see the map and the other robots.
    for (RobotState& r : robots) r.truth = physics.pose(r.body);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotState& r = robots[i];
      r.odom.update(r.encoders.leftCount(), r.encoders.rightCount());
      const bool due = r.laser && tick % static_cast<std::uint64_t>(r.spec->laser->every) == 0;
      // A due scan that nobody reads is skipped, not cast (it would not change any result).
      r.scanned = due && (r.spec->record_scans || (r.amcl && r.amcl->wantsScan(r.odom.pose())));
      if (due && !r.scanned) r.laser->skipScan();
      if (r.scanned) {
        footprints.clear();
        for (std::size_t j = 0; j < robots.size(); ++j)
          if (j != i)
            footprints.push_back(
                {robots[j].truth, robots[j].spec->body.length, robots[j].spec->body.width});
        r.laser->scan(r.truth, footprints, r.scan);
      }
    }
    // 2 localize.
    for (RobotState& r : robots) {
      switch (r.spec->localization) {
        case LocalizationKind::kTruth:
          r.estimate = r.truth;
          break;
        case LocalizationKind::kOdometry:
          r.estimate = r.odom.pose();
          break;
        case LocalizationKind::kAmcl:
          r.amcl->update(r.odom.pose(), r.scanned ? &r.scan : nullptr, r.spec->laser->mount);
          r.estimate = r.amcl->pose(r.odom.pose());
          break;
      }
    }
    // 3 communicate.
    network.deliver(tick, inboxes);
    // 4 control.
    bool finished = true;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotState& r = robots[i];
      if (tick % static_cast<std::uint64_t>(r.spec->control_every) == 0) {
        Observation obs;
        obs.tick = tick;
        obs.time = static_cast<double>(tick) * dt;
        obs.pose = r.estimate;
        obs.inbox = inboxes[i];
        ControlOutput out;
        r.controller->compute(obs, out);
        r.cmd = out.cmd;
        r.waiting = out.waiting;
        inboxes[i].clear();
        for (Message& m : out.outbox) {
          m.from = r.spec->name;
          m.sent_tick = tick;
          m.seq = seq++;
          network.send(static_cast<int>(i), m, tick);
        }
      }
      finished = finished && r.controller->finished();
    }
    all_finished = finished;
    // 5 actuate: the firmware maps the command with the nominal geometry; the true wheels move
    // the body.
    for (RobotState& r : robots) {
      const WheelSpeeds target = wheelTargets(r.cmd, r.spec->body);
      r.wheels = limitAcceleration(target, r.wheels, dt, r.spec->body);
      const WheelEncoders::Slip slip = r.encoders.turn(r.wheels.left * dt, r.wheels.right * dt);
      const WheelSpeeds ground{r.wheels.left * slip.left, r.wheels.right * slip.right};
      physics.drive(r.body, trueBodyTwist(ground, r.spec->body));
    }
    // 6 physics.
    physics.step();
    // 7 record (const views only).
    std::vector<int> begun(robots.size(), 0);
    for (const ContactEvent& c : physics.contactsBegun())
      ++begun[static_cast<std::size_t>(c.robot)];
    const bool record = (tick + 1) % static_cast<std::uint64_t>(spec.record_every) == 0;
    if (record) time.push_back(static_cast<double>(tick + 1) * dt);
    std::vector<Pose2> now_poses(robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) now_poses[i] = physics.pose(robots[i].body);
    const double t_now = static_cast<double>(tick + 1) * dt;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotState& r = robots[i];
      const Pose2& now = now_poses[i];
      for (std::size_t j = 0; j < robots.size(); ++j)
        if (j != i)
          r.min_separation =
              std::min(r.min_separation, (now.position() - now_poses[j].position()).norm());
      if (r.formation) {
        r.formation->add(t_now, now, now_poses[static_cast<std::size_t>(r.leader)], r.waiting, dt);
        if (record) {
          r.formation_distance_rec.data.push_back(r.formation->distance());
          r.formation_target_rec.data.insert(
              r.formation_target_rec.data.end(),
              {r.formation->target().x(), r.formation->target().y()});
        }
      }
      r.true_distance += (now.position() - r.truth.position()).norm();
      r.metrics.add(r.estimate, now, r.odom.pose());
      if (r.spec->localization != LocalizationKind::kTruth) {
        // Localisation error of the pose the controller used this tick, against the truth it
        // was formed from; "converged" from the first tick under 10 cm (the thesis's e_max).
        const double err = (r.estimate.position() - r.truth.position()).norm();
        if (!r.loc_converged && err <= 0.1) r.loc_converged = true;
        if (r.loc_converged) {
          r.loc_error.add(err);
          r.heading_error.add(wrapAngle(r.estimate.theta - r.truth.theta));
          r.loc_errors.push_back(err);
        }
      }
      if (r.amcl && record)
        r.particles_rec.data.push_back(static_cast<double>(r.amcl->particleCount()));
      if (r.scanned && r.spec->record_scans) {
        r.scan_rec.cols = r.scan.ranges.size();
        r.scan_rec.data.insert(r.scan_rec.data.end(), r.scan.ranges.begin(), r.scan.ranges.end());
        r.scan_time_rec.data.push_back(static_cast<double>(tick) * dt);
      }
      r.metrics.addContacts(begun[i], physics.touching(r.body) > 0, dt);
      if (record) {
        push(r.truth_rec, now);
        push(r.odom_rec, r.odom.pose());
        push(r.est_rec, r.estimate);
        push(r.cmd_rec, r.cmd);
      }
    }
    ++tick;
  }
};

Simulation::Simulation(const ScenarioSpec& spec, const ControllerRegistry& registry)
    : state_(std::make_unique<State>(spec, registry)) {}
Simulation::~Simulation() = default;

void Simulation::step() { state_->step(); }
bool Simulation::done() const {
  return state_->tick >= state_->spec.max_ticks || state_->all_finished;
}
void Simulation::run() {
  while (!done()) step();
}
std::uint64_t Simulation::tick() const { return state_->tick; }
std::size_t Simulation::robotCount() const { return state_->robots.size(); }
Pose2 Simulation::truePose(std::size_t i) const {
  return state_->physics.pose(state_->robots[i].body);
}
Pose2 Simulation::estimate(std::size_t i) const { return state_->robots[i].estimate; }
Pose2 Simulation::odometry(std::size_t i) const { return state_->robots[i].odom.pose(); }
void Simulation::teleport(std::size_t i, const Pose2& pose) {
  state_->physics.setPose(state_->robots[i].body, pose);
}
Twist Simulation::command(std::size_t i) const { return state_->robots[i].cmd; }

RunResult Simulation::result() const {
  const State& s = *state_;
  RunResult out;
  out.time = s.time;
  out.ticks = s.tick;
  out.end_reason = s.all_finished ? "finished" : "duration";
  for (const RobotState& r : s.robots) {
    RobotResult rr;
    rr.name = r.spec->name;
    rr.attrs["controller"] = r.spec->controller_type;
    rr.attrs["localization"] = localizationName(r.spec->localization);
    if (!r.spec->leader.empty()) rr.attrs["leader"] = r.spec->leader;
    rr.series = {r.truth_rec, r.odom_rec, r.est_rec, r.cmd_rec};
    if (s.robots.size() > 1) rr.metrics["min_separation"] = r.min_separation;
    if (r.amcl) rr.series.push_back(r.particles_rec);
    if (r.spec->record_scans) {
      rr.series.push_back(r.scan_rec);
      rr.series.push_back(r.scan_time_rec);
    }
    if (r.spec->localization != LocalizationKind::kTruth) {
      rr.metrics["localization_error_rms"] = r.loc_error.rms();
      rr.metrics["localization_error_max"] = r.loc_error.max();
      rr.metrics["heading_error_rms"] = r.heading_error.rms();
      rr.metrics["localization_error_p95"] = percentile(r.loc_errors, 0.95);
    }
    if (r.formation) {
      const FormationGoal& g = r.formation->goal();
      rr.series.push_back(r.formation_distance_rec);
      rr.series.push_back(r.formation_target_rec);
      rr.attrs["formation_kind"] =
          g.kind == FormationGoal::Kind::kOffset ? "offset" : "along_track";
      rr.number_attrs["d_target"] = g.d_target;
      rr.number_attrs["band"] = g.band;
      if (g.kind == FormationGoal::Kind::kOffset) {
        rr.number_attrs["offset_x"] = g.offset.x();
        rr.number_attrs["offset_y"] = g.offset.y();
      }
      r.formation->write(rr.metrics);
      // String stability along a chain: how much this follower's steady error amplifies its
      // leader's (> 1 grows down the chain).
      const RobotState& l = s.robots[static_cast<std::size_t>(r.leader)];
      if (l.formation)
        rr.metrics["error_amplification"] =
            r.formation->steadyErrorRms() / l.formation->steadyErrorRms();
    }
    if (r.spec->path)
      for (const Vec2& p : r.spec->path->points())
        rr.path_xy.insert(rr.path_xy.end(), {p.x(), p.y()});
    r.metrics.write(rr.metrics, r.true_distance);
    out.robots.push_back(std::move(rr));
  }
  return out;
}

RunResult runScenario(const ScenarioSpec& spec, const ControllerRegistry& registry) {
  Simulation sim(spec, registry);
  sim.run();
  return sim.result();
}

}  // namespace formsim
