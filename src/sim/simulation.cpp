#include "sim/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "control/localization_gate.hpp"
#include "localization/amcl.hpp"
#include "metrics/run_metrics.hpp"
#include "metrics/tick_view.hpp"
#include "physics/world.hpp"
#include "robot/odometry.hpp"
#include "sensors/laser.hpp"
#include "sim/recorder.hpp"
#include "spatial/point_grid.hpp"

namespace formsim {

namespace {

// One robot's mutable state: hardware, belief, controller memory. Its metrics and records live
// in the run's RunMetrics and Recorder, which see it only through a TickView.
struct RobotState {
  const RobotSpec* spec = nullptr;
  int body = -1;
  std::unique_ptr<Controller> controller;
  WheelEncoders encoders;
  Odometry odom;
  WheelSpeeds wheels;  // true wheel speeds, rad/s
  Twist cmd;
  bool waiting = false;
  std::optional<std::uint64_t> finish_tick;  // when the controller first reported finished
  Pose2 truth, estimate;  // truth: at the start of the tick, what sensing and metrics use
  int leader = -1;
  // Sensing and localisation beyond odometry.
  std::unique_ptr<LaserScanner> laser;
  LaserScan scan;
  bool scanned = false;                  // a scan was taken this tick
  std::vector<std::uint8_t> beams_read;  // the beams the scan's readers read; empty: all
  std::unique_ptr<AmclLocalizer> amcl;
  bool amcl_updated = false;                // the filter ran an update this tick
  std::array<double, 11> confidence_row{};  // its kConfidenceSeries row
  // With `localization.until_localized`: the gate, and this tick's row of kGateSeries when its
  // state changed (a row at each change, the first at tick 0).
  std::optional<LocalizationGate> gate;
  std::array<double, 3> gate_row{};
  Pose2 gate_estimate, gate_odom;  // the estimate and odometry at the last filter update
  bool gate_changed = false;
  // Held at the start until the robots of its formation are ready: its own gate's trust and
  // the readiness heard from every other gated robot linked to it (`ready_peers`, and which
  // of them have been heard). A robot starts once; after that only its own gate holds it.
  std::vector<int> ready_peers;
  std::vector<bool> heard_ready;
  std::size_t heard_count = 0;
  bool started = true;
  std::uint64_t acting_since = 0;       // the tick it started acting
  bool controller_reads_laser = false;  // ControllerInfo::reads_laser
  bool filter_reads_laser = false;      // safety_filter.use_laser
  ControlOutput output;                 // scratch of the control step
  // With a safety filter: the controller's command (cmd is the filtered one), the filter, what
  // it did over the run and this tick's reading of it.
  Twist nominal;
  std::optional<BarrierFilter> filter;
  FilterOutcome::State filter_state = FilterOutcome::State::kPassed;
  std::uint64_t filter_ticks = 0, filter_modified = 0, filter_braked = 0, filter_brakes = 0;
  std::array<double, 3> filter_reading{};
};

constexpr const char* kScanSeries = "scan";  // the laser's ranges in the run file
// The safety filter's state (0 passed, 1 modified, 2 braked) and the nominal v, omega, per tick.
constexpr const char* kFilterSeries = "safety_filter";
// AMCL's confidence at each filter update: its covariance, best cluster, fit, recovery and
// whether the localized rule holds (series_catalog.cpp).
constexpr const char* kConfidenceSeries = "amcl_confidence";
// A gated robot's state (GateState), whether the localized rule holds and the recovery signal,
// at each change of state.
constexpr const char* kGateSeries = "localized";
constexpr const char* kTopicReady = "localized";  // a gated robot's readiness to its formation
// s a ready robot keeps telling its formation after it started, for peers behind lost messages.
constexpr double kReadyRepeat = 1.0;

std::array<double, 11> confidenceRow(const PoseConfidence& c) {
  const Eigen::Matrix3d& v = c.covariance;
  // clang-format off
  return {v(0, 0), v(0, 1), v(0, 2), v(1, 1), v(1, 2), v(2, 2),
          c.best_weight, static_cast<double>(c.clusters), c.fit, c.recovery,
          c.localized ? 1.0 : 0.0};
  // clang-format on
}

// Static bodies before any robot, in the geometry's order.
void addStaticGeometry(PhysicsWorld& physics, const StaticGeometry& g) {
  for (const WorldSpec::Box& b : g.boxes) physics.addBox(b.center, b.size, b.angle);
  for (const WorldSpec::Wall& w : g.walls) physics.addWall(w.points, w.closed);
  for (const MapRectangle& m : g.map_rectangles) physics.addBox(m.center, m.size, m.angle);
}

void writeFormationAttrs(const FormationGoal& g, RobotResult& rr) {
  rr.attrs["formation_kind"] = g.kind == FormationGoal::Kind::kOffset ? "offset" : "along_track";
  rr.number_attrs["d_target"] = g.d_target;
  rr.number_attrs["band"] = g.band;
  if (g.kind == FormationGoal::Kind::kOffset) {
    rr.number_attrs["offset_x"] = g.offset.x();
    rr.number_attrs["offset_y"] = g.offset.y();
  }
}

// A filtered robot's record of its filter: the fraction of ticks it changed or braked the
// command, the ticks it braked and how often it began to.
void writeFilterMetrics(const RobotState& r, MetricMap& out) {
  if (!r.filter) return;
  const double ticks = static_cast<double>(std::max<std::uint64_t>(1, r.filter_ticks));
  out["filter_active"] = static_cast<double>(r.filter_modified + r.filter_braked) / ticks;
  out["filter_braked"] = static_cast<double>(r.filter_braked) / ticks;
  out["filter_brakes"] = static_cast<double>(r.filter_brakes);
}

}  // namespace

struct Simulation::State {
  const ScenarioSpec& spec;
  PhysicsWorld physics;
  Network network;
  // The safety filters' announcements travel apart from the controllers' messages, so a
  // controller never reads them and a run without filters has exactly the traffic it had.
  Network safety_network;
  bool any_filter = false;
  // Gated robots' readiness, apart from the controllers' messages like the filters'.
  Network gate_network;
  bool any_gate = false;
  std::vector<std::vector<Message>> gate_inboxes;
  std::vector<RobotState> robots;
  std::vector<std::vector<Message>> inboxes;
  std::vector<std::vector<Message>> safety_inboxes;
  std::uint64_t safety_seq = 0;
  std::uint64_t tick = 0;
  std::uint64_t seq = 0;
  bool all_finished = false;
  // Built after the controllers, which declare the formations the metrics judge.
  std::optional<RunMetrics> metrics;
  std::optional<Recorder> recorder;
  std::vector<Vec2> sense_positions;  // scratch: true positions at the sense phase
  PointGrid robot_grid;               // over sense_positions, built at a tick's 1st scan
  bool robots_indexed = false;
  // The robots' bodies in robot_grid's order, so that a scan reads its neighbours in runs,
  // each prepared by the first scan that sees it (when: tick + 1, else 0); and where each
  // robot's body is in that order.
  std::vector<SeenBody> grid_bodies;
  std::vector<std::uint64_t> grid_bodies_tick;
  std::vector<std::uint32_t> grid_slot;
  // Whether a tick prepares every body when it indexes the robots, not each at its first scan:
  // where a quarter of the robots or more read their scans, nearly every body is seen, and
  // checking at every scan whether each is prepared cost more than the sincos it saves.
  bool prepare_every_body = false;
  std::vector<std::span<const SeenBody>> seen;  // scratch: the runs one scan can see
  double max_body_reach = 0.0;                  // the largest body half diagonal
  std::vector<RobotTick> robot_ticks;           // scratch for the record phase's view
  std::vector<std::vector<Reading>> readings;   // scratch: each robot's kept readings
  std::vector<ParticleCloud> clouds;            // scratch: the clouds the recorder may keep

  State(const ScenarioSpec& s, const ControllerRegistry& registry)
      : spec(s),
        physics(s.dt),
        network(s.seed),
        safety_network(streamSeed(s.seed, "", "safety")),
        gate_network(streamSeed(s.seed, "", "gate")) {
    addStaticGeometry(physics, spec.built_world.geometry);
    physics.setRobotCollisions(spec.world.robot_collisions);
    physics.setStepEveryBody(spec.world.step_every_body);
    physics.setSolver(spec.world.solver.velocity_iterations, spec.world.solver.position_iterations,
                      spec.world.solver.continuous);

    robots.resize(spec.robots.size());
    inboxes.resize(spec.robots.size());
    for (std::size_t i = 0; i < spec.robots.size(); ++i) {
      const RobotSpec& rs = spec.robots[i];
      RobotState& r = robots[i];
      r.spec = &rs;
      r.body = physics.addRobot(rs.start, rs.body.length, rs.body.width, rs.body.mass);
      r.encoders = WheelEncoders(rs.encoders, rs.body.trueLeftRadius(), rs.body.trueRightRadius(),
                                 streamSeed(spec.seed, rs.name, "encoders"));
      r.odom = Odometry(rs.body, rs.encoders.ticks_per_rev, rs.start);
      r.truth = r.estimate = rs.start;
      if (rs.laser)
        r.laser = std::make_unique<LaserScanner>(*rs.laser, spec.built_world.sensing.caster(),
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
      r.controller_reads_laser = info->reads_laser;
      r.filter_reads_laser = rs.laser && rs.safety_filter && rs.safety_filter->use_laser;
      r.controller->configure(rs.controller_params, controllerContext(spec, rs));
      r.controller->reset(r.estimate);
      r.gate_estimate = r.estimate;
      r.gate_odom = r.odom.pose();
      if (rs.gate)
        r.gate.emplace(*rs.gate, rs.amcl->params.localized_updates, rs.gate->wait_for_formation,
                       spec.dt, 0.5 * std::hypot(rs.body.length, rs.body.width), rs.laser->mount);
      // A scan that only the filter reads needs only the filter's beams.
      if (r.laser && r.amcl && !rs.record_scans && !r.controller_reads_laser &&
          !r.filter_reads_laser && !(r.gate && r.gate->readsLaser())) {
        r.beams_read = r.amcl->beamsRead(static_cast<std::size_t>(rs.laser->beams));
        r.laser->caster().prepareHitBounds();  // here, not in the tick loop
      }
    }
    // Formation links: each leader -> follower edge carries the leader's messages.
    for (std::size_t i = 0; i < spec.robots.size(); ++i) {
      const RobotSpec& rs = spec.robots[i];
      if (rs.leader.empty()) continue;
      const int l = spec.robotIndex(rs.leader);
      robots[i].leader = l;
      LinkParams params = spec.network;
      for (const auto& o : spec.links)
        if (o.from == rs.leader && o.to == rs.name) params = o.params;
      network.addLink(l, static_cast<int>(i), rs.leader, rs.name, params);
    }
    // Links a controller asks for besides its leader's (a consensus graph's neighbours), after
    // every leader link so that scenarios without them build the same network as before. They
    // take the `network` parameters (`links:` overrides name formation links only).
    for (std::size_t i = 0; i < spec.robots.size(); ++i)
      for (const std::string& from : robots[i].controller->listensTo())
        network.addLink(spec.robotIndex(from), static_cast<int>(i), from, spec.robots[i].name,
                        spec.network);
    buildFilters();
    buildGates();
    buildObservers();
    sense_positions.resize(robots.size());
    grid_bodies.resize(robots.size());
    grid_bodies_tick.assign(robots.size(), 0);
    grid_slot.resize(robots.size());
    robot_grid.reserve(robots.size());
    seen.reserve(3 * robots.size() + 2);  // a run per row of cells, at most 3N + 1 (PointGrid)
    for (const RobotSpec& rs : spec.robots)
      max_body_reach = std::max(max_body_reach, 0.5 * std::hypot(rs.body.length, rs.body.width));
    std::size_t scans_read = 0;
    for (const RobotState& r : robots)
      scans_read += r.laser && (r.spec->record_scans || r.controller_reads_laser ||
                                r.filter_reads_laser || r.amcl || r.gate);
    prepare_every_body = 4 * scans_read >= robots.size();
  }

  // Each filtered robot announces to every other filtered robot.
  void buildFilters() {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RobotSpec& rs = spec.robots[i];
      if (!rs.safety_filter) continue;
      any_filter = true;
      const FilterLimits limits{rs.body.maxSpeed(), 0.5 * rs.body.wheel_separation};
      robots[i].filter.emplace(*rs.safety_filter, limits, robots.size(), spec.dt);
      for (std::size_t j = 0; j < robots.size(); ++j)
        if (j != i && spec.robots[j].safety_filter)
          safety_network.addLink(static_cast<int>(i), static_cast<int>(j), rs.name,
                                 spec.robots[j].name, spec.network);
    }
    if (any_filter) {
      safety_inboxes.resize(robots.size());
      // Room for a few ticks' announcements from everyone (jitter bunches them).
      for (std::vector<Message>& inbox : safety_inboxes) inbox.reserve(4 * robots.size());
    }
  }

  // The formations' start: a gated robot that waits for its formation is a ready peer of every
  // robot linked to it (by a leader or a controller's listensTo, either way, transitively),
  // which then starts only once it has heard that peer ready; the peer tells them over links
  // with `network`'s settings.
  void buildGates() {
    for (const RobotState& r : robots) any_gate = any_gate || r.gate.has_value();
    if (!any_gate) return;
    const std::size_t n = robots.size();
    std::vector<std::size_t> root(n);
    for (std::size_t i = 0; i < n; ++i) root[i] = i;
    const auto find = [&](std::size_t i) {
      while (root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    const auto join = [&](int a, std::size_t b) {
      if (a >= 0) root[find(static_cast<std::size_t>(a))] = find(b);
    };
    for (std::size_t i = 0; i < n; ++i) {
      join(robots[i].leader, i);
      for (const std::string& from : robots[i].controller->listensTo())
        join(spec.robotIndex(from), i);
    }
    for (std::size_t j = 0; j < n; ++j) {
      const RobotState& peer = robots[j];
      if (!peer.gate || !peer.spec->gate->wait_for_formation) continue;
      for (std::size_t i = 0; i < n; ++i)
        if (i != j && find(i) == find(j)) {
          robots[i].ready_peers.push_back(static_cast<int>(j));
          gate_network.addLink(static_cast<int>(j), static_cast<int>(i), peer.spec->name,
                               robots[i].spec->name, spec.network);
        }
    }
    for (RobotState& r : robots) {
      r.heard_ready.assign(r.ready_peers.size(), false);
      r.started = !r.gate && r.ready_peers.empty();
    }
    gate_inboxes.resize(n);
  }

  // The metrics and the recorder: what each robot is measured on and which series it keeps.
  void buildObservers() {
    std::vector<RobotMetricsSetup> measured(robots.size());
    std::vector<RobotRecordSetup> recorded(robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RobotState& r = robots[i];
      RobotMetricsSetup& m = measured[i];
      m.path = r.spec->path ? &*r.spec->path : nullptr;
      m.localized = r.spec->localization != LocalizationKind::kTruth;
      m.confidence = r.amcl != nullptr;
      m.gated = r.gate.has_value();
      m.leader = r.leader;
      // The scenario's formation, where it gives one, is the yardstick; else the controller's.
      if (r.leader >= 0)
        m.formation = r.spec->formation ? r.spec->formation->goal() : r.controller->formationGoal();
      if (m.formation)
        m.formation_reference = referencePath(static_cast<int>(i), m.formation->kind);
      RobotRecordSetup& rec = recorded[i];
      rec.particles = r.amcl != nullptr;
      if (r.spec->record_scans) {
        rec.readings.push_back(kScanSeries);
        rec.reading_every.push_back(static_cast<std::uint64_t>(r.spec->laser->every));
        rec.reading_values.push_back(static_cast<std::size_t>(r.spec->laser->beams));
      }
      if (r.amcl) {  // at most one update a scan
        rec.readings.push_back(kConfidenceSeries);
        rec.reading_every.push_back(static_cast<std::uint64_t>(r.spec->laser->every));
        rec.reading_values.push_back(std::tuple_size_v<decltype(r.confidence_row)>);
      }
      if (r.filter) rec.readings.push_back(kFilterSeries);  // every tick
      if (r.gate) {                                         // at changes
        rec.readings.push_back(kGateSeries);
        rec.reading_every.push_back(1);
        rec.reading_values.push_back(std::tuple_size_v<decltype(r.gate_row)>);
      }
      rec.formation = m.formation.has_value();
      rec.localized = m.localized;
      if (r.amcl && r.spec->amcl->record_particles_every) {
        rec.particle_every = r.spec->amcl->record_particles_every;
        rec.max_particles = static_cast<std::size_t>(r.spec->amcl->params.max_particles);
      }
      rec.events = spec.record_events;
    }
    metrics.emplace(measured, spec.steady_after);
    recorder.emplace(recorded, spec.record_every);
    // Everything a run records is known now: no allocation in the tick loop from here on.
    metrics->reserve(static_cast<std::size_t>(spec.max_ticks));
    std::vector<std::size_t> beams;
    for (const RobotState& r : robots) {
      const std::size_t laser_beams =
          r.spec->laser ? static_cast<std::size_t>(r.spec->laser->beams) : 0;
      beams.push_back(r.filter ? std::max<std::size_t>(laser_beams, 3) : laser_beams);
    }
    recorder->reserve(spec.max_ticks, beams);
    robot_ticks.resize(robots.size());
    readings.resize(robots.size());
    clouds.resize(robots.size());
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

  // The tick, in the order docs/architecture.md gives.
  void step() {
    sense();
    localize();
    if (any_gate) gateRobots();      // 2b localization gate
    network.deliver(tick, inboxes);  // 3 communicate
    if (any_filter) hearAnnouncements();
    if (any_gate) hearReadiness();
    control();
    if (any_gate) announceReadiness();
    if (any_filter) filterCommands();  // 4b safety filter
    actuate();
    physics.step();  // 6 physics
    countWheels();
    record();
    ++tick;
  }

  // 1 sense: true poses for the lasers, which see the map and the other robots; the odometry
  // integrated the encoder counts of the previous physics step at its end.
  void sense() {
    for (RobotState& r : robots) r.truth = physics.pose(r.body);
    robots_indexed = false;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotState& r = robots[i];
      const bool due = r.laser && tick % static_cast<std::uint64_t>(r.spec->laser->every) == 0;
      if (due && r.gate && r.gate->wantsUpdatesStanding()) r.amcl->forceUpdate();
      // A due scan that nobody reads is skipped, not cast (it would not change any result).
      r.scanned =
          due && (r.spec->record_scans || r.controller_reads_laser || r.filter_reads_laser ||
                  (r.gate && r.gate->readsLaser()) || (r.amcl && r.amcl->wantsScan(r.odom.pose())));
      if (due && !r.scanned) r.laser->skipScan();
      if (r.scanned) scan(i);
    }
  }

  // Prepares the body at position k of the grid's order for this tick's scans.
  void prepare(std::size_t k) {
    const RobotState& o = robots[robot_grid.order()[k]];
    grid_bodies[k] = SeenBody::of({o.truth, o.spec->body.length, o.spec->body.width});
    grid_bodies_tick[k] = tick + 1;
  }

  // The other robots a scan can see: those in the cells of a grid of the robots' positions
  // (built at a tick's first scan) that the laser's range reaches, handed to it as runs of
  // bodies in the grid's order. A body is prepared once per tick, by the first scan that sees
  // it; the laser drops those out of its reach.
  void scan(std::size_t i) {
    if (!robots_indexed) {
      for (std::size_t j = 0; j < robots.size(); ++j)
        sense_positions[j] = robots[j].truth.position();
      robot_grid.build(sense_positions);
      const std::span<const std::uint32_t> order = robot_grid.order();
      for (std::size_t k = 0; k < order.size(); ++k) {
        grid_slot[order[k]] = static_cast<std::uint32_t>(k);
        if (prepare_every_body) prepare(k);
      }
      robots_indexed = true;
    }
    const RobotState& r = robots[i];
    const LaserParams& lp = *r.spec->laser;
    const Vec2 sensor = r.truth.position() + rotate(lp.mount.position(), r.truth.theta);
    seen.clear();
    robot_grid.forEachRunWithin(sensor, lp.range_max + max_body_reach,
                                [&](std::uint32_t begin, std::uint32_t end) {
                                  if (!prepare_every_body)
                                    for (std::uint32_t k = begin; k < end; ++k)
                                      if (grid_bodies_tick[k] != tick + 1) prepare(k);
                                  seen.emplace_back(grid_bodies.data() + begin, end - begin);
                                });
    robots[i].laser->scanAmong(r.truth, {seen, &grid_bodies[grid_slot[i]]}, robots[i].scan,
                               r.beams_read);
  }

  // 2 localize: the estimate each controller sees this tick.
  void localize() {
    for (RobotState& r : robots) {
      switch (r.spec->localization) {
        case LocalizationKind::kTruth:
          r.estimate = r.truth;
          break;
        case LocalizationKind::kOdometry:
          r.estimate = r.odom.pose();
          break;
        case LocalizationKind::kAmcl:
          r.amcl_updated =
              r.amcl->update(r.odom.pose(), r.scanned ? &r.scan : nullptr, r.spec->laser->mount);
          if (r.amcl_updated) r.confidence_row = confidenceRow(r.amcl->confidence());
          r.estimate = r.amcl->pose(r.odom.pose());
          break;
      }
    }
  }

  // 2b: each gate judges the estimate its localizer just formed.
  void gateRobots() {
    for (RobotState& r : robots) {
      if (!r.gate) continue;
      // How far the update moved the estimate from where the odometry carried the last one.
      double jump = 0.0;
      if (r.amcl_updated) {
        const Pose2 carried =
            composePose(r.gate_estimate, relativePose(r.gate_odom, r.odom.pose()));
        jump = (r.estimate.position() - carried.position()).norm();
        r.gate_estimate = r.estimate;
        r.gate_odom = r.odom.pose();
      }
      r.gate_changed = r.gate->update(r.amcl->confidence(), r.amcl_updated, jump) || tick == 0;
      if (r.gate_changed) recordGate(r);
    }
  }

  void recordGate(RobotState& r) {
    const PoseConfidence& c = r.amcl->confidence();
    r.gate_row = {static_cast<double>(r.gate->state()), c.localized ? 1.0 : 0.0, c.recovery};
    r.gate_changed = true;
  }

  // 3c: readiness heard; a robot whose formation is ready starts.
  void hearReadiness() {
    gate_network.deliver(tick, gate_inboxes);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotState& r = robots[i];
      for (const Message& m : gate_inboxes[i]) {
        const int from = spec.robotIndex(m.from);
        for (std::size_t k = 0; k < r.ready_peers.size(); ++k)
          if (r.ready_peers[k] == from && !r.heard_ready[k]) {
            r.heard_ready[k] = true;
            ++r.heard_count;
          }
      }
      gate_inboxes[i].clear();
      if (r.started || r.heard_count < r.ready_peers.size()) continue;
      if (r.gate && !(r.gate->ready() && (r.gate->acting() || r.gate->formationReady()))) continue;
      if (r.gate) recordGate(r);
      r.started = true;
      r.acting_since = tick;
      // Its first step: the estimate it trusts now, not the one it was built with.
      if (r.gate) r.controller->reset(r.estimate);
    }
  }

  // 4c: a gated robot that is ready tells its formation, until a while after it started.
  void announceReadiness() {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RobotState& r = robots[i];
      if (!r.gate || !r.gate->ready() || !r.spec->gate->wait_for_formation) continue;
      if (r.started && static_cast<double>(tick - r.acting_since) * spec.dt > kReadyRepeat)
        continue;
      gate_network.send(static_cast<int>(i), Message{kTopicReady, r.spec->name, tick, 0, {}}, tick);
    }
  }

  // Whether the robot's controller drives this tick: not while its gate holds it, nor before
  // its formation started.
  bool acts(const RobotState& r) const { return r.started && (!r.gate || r.gate->acting()); }

  // 4 control: controllers whose rate divides the tick compute; their outboxes are sent. A
  // robot held by its gate drives the gate's command instead (its inbox keeps what arrives).
  void control() {
    bool finished = true;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotState& r = robots[i];
      if (any_gate && !acts(r)) {
        r.cmd = r.nominal =
            r.gate ? r.gate->command(r.scan.ranges.empty() ? nullptr : &r.scan) : Twist{};
        r.waiting = true;
      } else if (tick % static_cast<std::uint64_t>(r.spec->control_every) == 0) {
        controlStep(i);
      }
      const bool done = robots[i].controller->finished();
      if (done && !robots[i].finish_tick) robots[i].finish_tick = tick;
      finished = finished && done;
    }
    all_finished = finished;
  }

  void controlStep(std::size_t i) {
    RobotState& r = robots[i];
    Observation obs;
    obs.tick = tick;
    obs.time = static_cast<double>(tick) * spec.dt;
    obs.pose = r.estimate;
    obs.inbox = inboxes[i];
    obs.scan = r.scanned && r.controller_reads_laser ? &r.scan : nullptr;
    obs.confidence = r.amcl ? &r.amcl->confidence() : nullptr;
    // Reused: the outbox keeps its capacity from step to step.
    ControlOutput& out = r.output;
    out.cmd = {};
    out.waiting = false;
    out.outbox.clear();
    r.controller->compute(obs, out);
    r.cmd = out.cmd;
    r.nominal = out.cmd;
    r.waiting = out.waiting;
    inboxes[i].clear();
    for (Message& m : out.outbox) {
      m.from = r.spec->name;
      m.sent_tick = tick;
      m.seq = seq++;
      network.send(static_cast<int>(i), m, tick);
    }
  }

  // 3b: the filters learn where their neighbours were, as announced.
  void hearAnnouncements() {
    safety_network.deliver(tick, safety_inboxes);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (!robots[i].filter) continue;
      for (const Message& m : safety_inboxes[i])
        robots[i].filter->hear(static_cast<std::size_t>(spec.robotIndex(m.from)), m.data,
                               m.sent_tick);
      safety_inboxes[i].clear();
    }
  }

  // 4b safety filter: every tick (the neighbours move between control steps), from the held
  // nominal command; then the robot announces its pose and the command it will drive.
  void filterCommands() {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotState& r = robots[i];
      if (!r.filter) continue;
      const LaserScan* scan = r.laser && r.filter->params().use_laser ? &r.scan : nullptr;
      const FilterOutcome o = r.filter->filter(r.estimate, r.nominal, tick, scan,
                                               r.laser ? r.spec->laser->mount : Pose2{});
      r.cmd = o.cmd;
      ++r.filter_ticks;
      r.filter_modified += o.state == FilterOutcome::State::kModified;
      r.filter_braked += o.state == FilterOutcome::State::kBraked;
      r.filter_brakes += o.state == FilterOutcome::State::kBraked &&
                         r.filter_state != FilterOutcome::State::kBraked;
      r.filter_state = o.state;
      r.filter_reading = {static_cast<double>(o.state), r.nominal.v, r.nominal.omega};
      if (!r.filter->announces(tick)) continue;
      Message m{kTopicSafetyPose, r.spec->name, tick, safety_seq++,
                r.filter->announcement(r.estimate, r.cmd)};
      safety_network.send(static_cast<int>(i), m, tick);
    }
  }

  // 5 actuate: the firmware maps the command with the nominal geometry; the true wheels move
  // the body.
  void actuate() {
    const double dt = spec.dt;
    for (RobotState& r : robots) {
      const WheelSpeeds target = wheelTargets(r.cmd, r.spec->body);
      r.wheels = limitAcceleration(target, r.wheels, dt, r.spec->body);
      const WheelEncoders::Slip slip = r.encoders.turn(r.wheels.left * dt, r.wheels.right * dt);
      const WheelSpeeds ground{r.wheels.left * slip.left, r.wheels.right * slip.right};
      physics.drive(r.body, trueBodyTwist(ground, r.spec->body));
    }
  }

  // 6 physics, continued: the odometry integrates the counts of the step just taken, so at the
  // record phase it describes the same instant as the truth after the step. The controllers
  // see the same odometry as before (next tick's sense), only the record is no longer a tick
  // behind.
  void countWheels() {
    for (RobotState& r : robots) r.odom.update(r.encoders.leftCount(), r.encoders.rightCount());
  }

  // The estimate at the end of the tick, the instant the record describes: the localiser's
  // belief carried to the new odometry (for AMCL its correction composed with the odometry,
  // what ROS's map -> odom -> base transform chain gives between filter updates).
  Pose2 estimateNow(const RobotState& r) const {
    switch (r.spec->localization) {
      case LocalizationKind::kTruth:
        return physics.pose(r.body);
      case LocalizationKind::kOdometry:
        return r.odom.pose();
      case LocalizationKind::kAmcl:
        return r.amcl->pose(r.odom.pose());
    }
    return r.estimate;
  }

  // 7 record: metrics and series see the tick only through a const view.
  void record() {
    const TickView view = tickView();
    metrics->add(view);
    // Read only: the clouds draw nothing and leave the filter as it is.
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RobotState& r = robots[i];
      if (!r.amcl || !r.spec->amcl->record_particles_every) continue;
      clouds[i] = {r.amcl->filter().particles(),
                   relativePose(r.amcl->filterPose(), r.amcl->pose(r.odom.pose()))};
    }
    recorder->add(view, *metrics, clouds);
  }

  // The view fills only the scratch it points into; the robots and the world are read.
  TickView tickView() {
    for (RobotTick& t : robot_ticks) t.contacts_begun = t.robot_contacts_begun = 0;
    for (const ContactEvent& c : physics.contactsBegun()) {
      RobotTick& t = robot_ticks[static_cast<std::size_t>(c.robot)];
      ++t.contacts_begun;
      if (c.other >= 0) ++t.robot_contacts_begun;
    }
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RobotState& r = robots[i];
      RobotTick& t = robot_ticks[i];
      t.truth_before = r.truth;
      t.truth = physics.pose(r.body);
      t.estimate = r.estimate;
      t.estimate_now = estimateNow(r);
      t.odom = r.odom.pose();
      t.cmd = r.cmd;
      t.waiting = r.waiting;
      t.finished = r.finish_tick.has_value();
      t.touching = physics.touching(r.body) > 0;
      t.particles = r.amcl ? r.amcl->particleCount() : 0;
      t.confidence = r.amcl ? &r.amcl->confidence() : nullptr;
      readings[i].clear();
      if (r.scanned && r.spec->record_scans) readings[i].push_back({kScanSeries, r.scan.ranges});
      if (r.amcl_updated) readings[i].push_back({kConfidenceSeries, r.confidence_row});
      if (r.filter) readings[i].push_back({kFilterSeries, r.filter_reading});
      if (r.gate_changed) readings[i].push_back({kGateSeries, r.gate_row});
      t.gate = r.gate ? static_cast<int>(r.gate->state()) : -1;
      t.readings = readings[i];
    }
    return {tick, spec.dt, static_cast<double>(tick + 1) * spec.dt, robot_ticks};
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
bool Simulation::acting(std::size_t i) const {
  return !state_->any_gate || state_->acts(state_->robots[i]);
}
void Simulation::teleport(std::size_t i, const Pose2& pose) {
  state_->physics.setPose(state_->robots[i].body, pose);
}
Twist Simulation::command(std::size_t i) const { return state_->robots[i].cmd; }
const LaserScan* Simulation::latestScan(std::size_t i) const {
  const RobotState& r = state_->robots[i];
  return r.laser ? &r.scan : nullptr;
}

const PoseConfidence* Simulation::confidence(std::size_t i) const {
  const RobotState& r = state_->robots[i];
  return r.amcl ? &r.amcl->confidence() : nullptr;
}

MetricMap Simulation::metrics(std::size_t i) const {
  MetricMap out;
  state_->metrics->write(i, out);
  writeFilterMetrics(state_->robots[i], out);
  return out;
}
RunResult Simulation::result() const { return collect(*state_, /*take=*/false); }
RunResult Simulation::takeResult() { return collect(*state_, /*take=*/true); }

RunResult Simulation::collect(State& s, bool take) {
  RunResult out;
  out.time = s.recorder->time();
  out.ticks = s.tick;
  out.end_reason = s.all_finished ? EndReason::finished : EndReason::duration;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotState& r = s.robots[i];
    RobotResult rr;
    rr.name = r.spec->name;
    rr.attrs["controller"] = r.spec->controller_type;
    rr.attrs["localization"] = std::string(toString(r.spec->localization));
    if (!r.spec->leader.empty()) rr.attrs["leader"] = r.spec->leader;
    // Which robots finished tells a stalled follower from a run that was simply too short.
    if (r.finish_tick)
      rr.number_attrs["finish_time"] = static_cast<double>(*r.finish_tick) * s.spec.dt;
    if (take)
      s.recorder->take(i, rr);
    else
      s.recorder->write(i, rr);
    if (const FormationMetrics* f = s.metrics->formation(i)) writeFormationAttrs(f->goal(), rr);
    if (r.spec->path)
      for (const Vec2& p : r.spec->path->points())
        rr.path_xy.insert(rr.path_xy.end(), {p.x(), p.y()});
    s.metrics->write(i, rr.metrics);
    writeFilterMetrics(r, rr.metrics);
    out.robots.push_back(std::move(rr));
  }
  return out;
}

RunResult runScenario(const ScenarioSpec& spec, const ControllerRegistry& registry) {
  Simulation sim(spec, registry);
  sim.run();
  return sim.takeResult();
}

}  // namespace formsim
