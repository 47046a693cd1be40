#include "cli/generate_command.hpp"

#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/numeric_option.hpp"
#include "control/controller.hpp"
#include "core/config_error.hpp"
#include "io/atomic_write.hpp"
#include "io/run_file.hpp"
#include "scenario/loader.hpp"

namespace formsim::cli {

namespace {

// The Volksbot's collision box (robot/volksbot.hpp): half its diagonal is the radius of the
// circle every heading keeps the robot inside.
constexpr double kHalfDiagonal = 0.3905;  // sqrt(0.29^2 + 0.26^2) = 0.38949, rounded up
constexpr double kWallMargin = 1.0;       // m between the outermost robots and the wall
constexpr double kSpeed = 0.3;            // m/s, every generated robot's base speed

// Shortest text that reads back as the same double: the file says exactly what was computed.
std::string num(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string point(double x, double y) { return "[" + num(x) + ", " + num(y) + "]"; }

[[noreturn]] void bad(const std::string& flag, const std::string& message) {
  throw CLI::ValidationError(flag, message);
}

void squareWall(std::ostream& os, double cx, double cy, double half) {
  os << "world:\n  walls:\n    - points: [" << point(cx - half, cy - half) << ", "
     << point(cx + half, cy - half) << ", " << point(cx + half, cy + half) << ", "
     << point(cx - half, cy + half) << "]\n      closed: true\n";
}

void wallAround(std::ostream& os, double x0, double y0, double x1, double y1) {
  os << "world:\n  walls:\n    - points: [" << point(x0, y0) << ", " << point(x1, y0) << ", "
     << point(x1, y1) << ", " << point(x0, y1) << "]\n      closed: true\n";
}

std::string robotName(std::size_t i) { return "r" + std::to_string(i); }

// The command line that writes `o` (its defaults filled in), for the file's first line.
std::string commandLine(const GenerateOptions& o) {
  std::ostringstream os;
  os << "formsim generate " << o.kind << " --robots " << o.robots;
  if (o.kind == "swarm") {
    os << " --controller " << o.controller;
    if (o.laser_beams > 0)
      os << " --laser " << o.laser_beams << " --every " << o.laser_every << " --laser-range "
         << num(o.laser_range);
  }
  if (o.kind == "v") os << " --dx " << num(o.dx) << " --dy " << num(o.dy);
  if (o.kind != "v") os << " --spacing " << num(o.spacing);
  os << " --duration " << num(o.duration) << " --seed " << o.seed;
  return os.str();
}

void header(std::ostream& os, const GenerateOptions& o, const std::string& what,
            const std::string& name) {
  os << "# " << commandLine(o) << "\n";
  os << "# Written by the command above (with -o FILE); regenerate rather than edit.\n";
  os << "# " << what << "\n";
  os << "name: " << name << "\nseed: " << o.seed << "\nduration: " << num(o.duration) << "\n";
}

int lapsFor(double duration, double lap_length) {
  // One more than the duration needs, so the path outlasts the run; the schema allows 1000.
  const double laps = std::ceil(duration * kSpeed / lap_length) + 1.0;
  return static_cast<int>(std::min(laps, 1000.0));
}

// N robots on a square grid, `spacing` apart, in a walled square sized for them.
std::string swarm(const GenerateOptions& o) {
  const bool wander = o.controller == "wander";
  const std::size_t side =
      static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(o.robots))));
  const double extent = o.spacing * static_cast<double>(side);  // each robot owns a cell
  const double half = extent / 2.0 + kWallMargin;
  // Each giovanni robot's circle fills its cell but for a robot's width and a margin.
  const double radius = o.spacing / 2.0 - 0.5;
  const double lap = 2.0 * std::numbers::pi * radius;
  std::ostringstream os;
  header(os, o,
         wander ? "Robots wander (random walk, turning away from laser returns) in a walled square."
                : "Each robot drives its own circle with the giovanni controller.",
         "swarm_" + std::to_string(o.robots));
  // A swarm records one sample a second: 1,000 robots' every tick would be gigabytes.
  os << "record:\n  every: 100\n";
  squareWall(os, 0.0, 0.0, half);
  os << "robots:\n";
  // The 24-beam ring of the foot-bot: beams evenly spaced around the robot, none doubled at
  // the back (a 2 pi field of view would put the first and the last beam on the same ray).
  const double beams = static_cast<double>(o.laser_beams);
  const double fov = beams > 0.0 ? 2.0 * std::numbers::pi * (beams - 1.0) / beams : 0.0;
  for (std::size_t i = 0; i < o.robots; ++i) {
    const double cx = -extent / 2.0 + o.spacing * (0.5 + static_cast<double>(i % side));
    const double cy = -extent / 2.0 + o.spacing * (0.5 + static_cast<double>(i / side));
    os << "  " << robotName(i) << ":\n";
    if (wander) {
      // Headings spread by the golden angle, so neighbours do not all set off the same way.
      const double theta =
          wrapAngle(static_cast<double>(i) * std::numbers::pi * (3.0 - std::sqrt(5.0)));
      os << "    start: [" << num(cx) << ", " << num(cy) << ", " << num(theta) << "]\n";
    } else {
      // On the circle's lowest point, heading along it (counter-clockwise).
      os << "    start: [" << num(cx) << ", " << num(cy - radius) << ", 0]\n";
      os << "    path: {type: circle, center: " << point(cx, cy) << ", radius: " << num(radius)
         << ", spacing: 0.15, start_angle: -90, laps: " << lapsFor(o.duration, lap) << "}\n";
    }
    os << "    localization: truth\n";
    if (o.laser_beams > 0)
      os << "    laser: {beams: " << o.laser_beams << ", every: " << o.laser_every
         << ", fov: " << num(fov) << ", range_max: " << num(o.laser_range) << "}\n";
    os << "    controller: {type: " << o.controller << ", speed: " << num(kSpeed) << "}\n";
  }
  return os.str();
}

// A chain on a big rectangle: r0 leads, r(k+1) keeps `spacing` behind r(k) on its track. The
// followers start in a line behind the leader, each at the distance it is to hold.
std::string platoon(const GenerateOptions& o) {
  const double chain = o.spacing * static_cast<double>(o.robots - 1);
  // The rectangle is longer than twice the chain, so the leader never comes up behind its tail.
  const double width = std::max(20.0, chain / 2.0);
  const double height = width / 2.0;
  std::ostringstream os;
  header(os, o,
         "A platoon: r0 leads around a rectangle, each r(k+1) follows r(k) along its track "
         "(distance_follower, hysteresis speed control).",
         "platoon_" + std::to_string(o.robots));
  wallAround(os, -chain - 1.5, -1.5, width + 1.5, height + 1.5);
  os << "robots:\n";
  for (std::size_t i = 0; i < o.robots; ++i) {
    os << "  " << robotName(i) << ":\n";
    os << "    start: [" << num(-o.spacing * static_cast<double>(i)) << ", 0, 0]\n";
    os << "    localization: truth\n";
    if (i == 0) {
      os << "    path: {type: rectangle, corner: [0, 0], width: " << num(width)
         << ", height: " << num(height)
         << ", spacing: 0.5, laps: " << lapsFor(o.duration, 2.0 * (width + height)) << "}\n";
      os << "    controller: {type: leader, speed: " << num(kSpeed) << "}\n";
    } else {
      os << "    leader: " << robotName(i - 1) << "\n";
      os << "    controller: {type: distance_follower, speed: " << num(kSpeed)
         << ", d_target: " << num(o.spacing) << ", speed_control: hysteresis}\n";
    }
  }
  return os.str();
}

// A V: r0 leads; the followers form two wings, each robot keeping the offset (-dx, +-dy) to the
// one before it on its wing (chained, so each wing is a string whose stability
// error_amplification measures). Odd robots take the left wing, even ones the right. The leader
// drives a circle (a lasting disturbance down the wings) of radius 4x the wing's reach, so the
// outer wing tip needs at most 1.25x the leader's speed, within speed + bonus; a wing too long
// for the generators' 100 m radius flies straight instead.
std::string vFormation(const GenerateOptions& o) {
  const std::size_t wing = o.robots / 2;  // robots on the longer wing
  const double reach = static_cast<double>(wing) * o.dy;
  const double depth = static_cast<double>(wing) * o.dx;
  const double radius = std::max(10.0, 4.0 * reach);
  const bool circle = radius <= 100.0;
  std::ostringstream os;
  header(os, o,
         std::string("A V formation: r0 leads ") +
             (circle ? "around a circle" : "along a straight line") +
             "; each wing robot keeps the offset (-dx, +-dy) to the robot before it on its wing "
             "(offset_follower, along_track speed rule).",
         "v_" + std::to_string(o.robots));
  const double length = o.duration * kSpeed + 10.0;  // the line outlasts the run
  if (circle)
    squareWall(os, 0.0, radius, radius + reach + depth + 2.0);
  else
    wallAround(os, -depth - 2.0, -reach - 2.0, length + 2.0, reach + 2.0);
  os << "robots:\n";
  for (std::size_t i = 0; i < o.robots; ++i) {
    os << "  " << robotName(i) << ":\n";
    if (i == 0) {
      os << "    start: [0, 0, 0]\n    localization: truth\n";
      if (circle)
        os << "    path: {type: circle, center: [0, " << num(radius) << "], radius: " << num(radius)
           << ", spacing: 0.2, start_angle: -90, laps: "
           << lapsFor(o.duration, 2.0 * std::numbers::pi * radius) << "}\n";
      else
        os << "    path: {type: line, from: [0, 0], to: [" << num(length)
           << ", 0], spacing: 0.2}\n";
      os << "    controller: {type: leader, speed: " << num(kSpeed) << "}\n";
      continue;
    }
    const double k = static_cast<double>((i + 1) / 2);
    const double side = i % 2 == 1 ? 1.0 : -1.0;
    const std::size_t leader = i <= 2 ? 0 : i - 2;
    os << "    start: [" << num(-k * o.dx) << ", " << num(side * k * o.dy) << ", 0]\n";
    os << "    localization: truth\n    leader: " << robotName(leader) << "\n";
    os << "    controller: {type: offset_follower, speed: " << num(kSpeed)
       << ", offset: " << point(-o.dx, side * o.dy) << ", speed_rule: along_track}\n";
  }
  return os.str();
}

}  // namespace

std::string generateScenario(const GenerateOptions& given) {
  GenerateOptions o = given;
  if (o.robots < 1) bad("--robots", "must be at least 1");
  const bool swarm_kind = o.kind == "swarm";
  if (!swarm_kind && o.laser_beams > 0) bad("--laser", "only swarm robots get a laser");
  if (o.kind == "swarm" && o.controller != "wander" && o.controller != "giovanni")
    bad("--controller", "'" + o.controller + "' is not one of wander, giovanni");
  // Below these the robots (or the giovanni circles) would touch at the start.
  const double min_spacing = !swarm_kind ? 1.0 : o.controller == "giovanni" ? 2.0 : 1.0;
  if (o.spacing == 0.0) o.spacing = !swarm_kind ? 2.0 : o.controller == "giovanni" ? 3.0 : 1.5;
  if (o.spacing < min_spacing)
    bad("--spacing", "must be at least " + num(min_spacing) + " m for " + o.kind +
                         (swarm_kind ? " with " + o.controller : "") + ", got " + num(o.spacing));
  if (o.kind == "v" && std::hypot(o.dx, o.dy) < 1.0)
    bad("--dx", "the offset (-dx, dy) must be at least 1 m long, or neighbours touch");
  if (o.duration == 0.0) o.duration = swarm_kind ? 60.0 : 120.0;
  if (o.kind == "swarm" && o.laser_beams > 0) {
    // A laser casts on the walls rasterised at 5 cm with a 1 m margin, at most 4e7 cells
    // (docs/scenario.md, "Grid sizes"): a square of at most 316 m.
    const double side = std::ceil(std::sqrt(static_cast<double>(o.robots))) * o.spacing;
    if (side + 2.0 * kWallMargin + 2.0 > 316.0)
      bad("--robots", std::to_string(o.robots) + " robots " + num(o.spacing) +
                          " m apart need a world wider than a laser's 316 m grid");
  }
  if (o.kind == "swarm") return swarm(o);
  if (o.kind == "platoon") return platoon(o);
  return vFormation(o);
}

namespace {

struct GenerateArgs {
  GenerateOptions options;
  std::string output;
  bool force = false;
};

// The text is loaded before it is written, named as the file it becomes (so its relative paths
// resolve as they will there): what is renamed into place is a scenario formsim accepts (a
// generator bug is a runtime failure, exit 1, not bad input).
void writeChecked(const std::string& path, const std::string& text, bool force) {
  ControllerRegistry registry = builtinControllers();
  try {
    (void)loadScenario(parseScenarioText(text, path), LoadOptions{}, registry);
  } catch (const ConfigError& e) {
    throw std::runtime_error(std::string("the generated scenario does not load: ") + e.what());
  }
  writeAtomically(
      path, [&](const std::string& tmp) { writeFileBytes(tmp, text); },
      force ? Replace::allowed : Replace::never);
}

void addKind(CLI::App& generate, const std::string& kind, const std::string& description) {
  auto a = std::make_shared<GenerateArgs>();
  a->options.kind = kind;
  CLI::App* cmd = generate.add_subcommand(kind, description);
  addIntegerOption(*cmd, "--robots", a->options.robots, {1, 100000, "1 to 100000"},
                   "number of robots")
      ->required();
  if (kind == "swarm") {
    addIntegerOption(*cmd, "--laser", a->options.laser_beams, {2, 100000, "2 to 100000"},
                     "give each robot a laser ring of this many beams");
    addIntegerOption(*cmd, "--every", a->options.laser_every, {1, 1000000, "1 to 10^6"},
                     "physics ticks between two scans");
    addDecimalOption(*cmd, "--laser-range", a->options.laser_range, {0.1, 100.0, "0.1 to 100"},
                     "a number of metres", "the laser's range_max");
    cmd->add_option("--controller", a->options.controller, "wander or giovanni")
        ->check(CLI::IsMember({"wander", "giovanni"}));
  }
  if (kind == "v") {
    addDecimalOption(*cmd, "--dx", a->options.dx, {0.0, 100.0, "0 to 100"}, "a number of metres",
                     "each wing robot's distance behind the one before it");
    addDecimalOption(*cmd, "--dy", a->options.dy, {0.0, 100.0, "0 to 100"}, "a number of metres",
                     "each wing robot's distance beside the one before it");
  }
  if (kind != "v")
    addDecimalOption(*cmd, "--spacing", a->options.spacing, {0.0, 100.0, "0 (default) to 100"},
                     "a number of metres",
                     kind == "swarm" ? "grid spacing (default 1.5 for wander, 3 for giovanni)"
                                     : "distance between neighbours, their d_target (default 2)");
  addSecondsOption(
      *cmd, "--duration", a->options.duration, {0.0, 1e6, "0 (default) to 1e6"},
      kind == "swarm" ? "simulated seconds (default 60)" : "simulated seconds (default 120)");
  addIntegerOption(*cmd, "--seed", a->options.seed, {0, kMaxSeed, "0 to 2^53 - 1"},
                   "the scenario's seed");
  cmd->add_option("-o,--output", a->output, "scenario file to write")->required();
  cmd->add_flag("--force", a->force, "overwrite an existing file");
  cmd->callback([a] {
    int code = 0;
    try {
      const std::string text = generateScenario(a->options);
      code = guarded([&] {
        checkWritable(a->output, a->force);
        {
          // A signal from here on lets the file be written whole (or not at all) first.
          const DeferInterrupts writing;
          writeChecked(a->output, text, a->force);
        }
        if (interruptSignal() != 0) return exitCodeAfterInterrupt(0);
        std::printf("%s: %zu robot(s)\n", a->output.c_str(), a->options.robots);
        return 0;
      });
    } catch (const CLI::ValidationError& e) {
      std::cerr << "formsim: error: " << e.what() << "\n";
      code = 2;
    }
    setExitCode(code);
  });
}

}  // namespace

void addGenerateCommand(CLI::App& app) {
  CLI::App* generate = app.add_subcommand("generate", "Write a scenario for many robots");
  generate->require_subcommand(1);
  addKind(*generate, "swarm", "N robots wandering (or each on its circle) in a walled square");
  addKind(*generate, "platoon", "a chain of distance followers behind a leader on a rectangle");
  addKind(*generate, "v", "a V of offset followers on two wings behind a leader on a circle");
}

}  // namespace formsim::cli
