// libFuzzer harness: a ROS map (map_server YAML and its PGM image) read as a scenario's
// `world.map` is: readPgm, loadRosMap, then a scenario with a laser and AMCL in that map loaded
// and simulated for a few ticks (the map's origin, resolution and cells reach the ray caster and
// the likelihood field there).
//
// Input: the YAML text, then the separator line "#PGM", then the image's bytes; the YAML names
// the image `image.pgm`. Without the separator the input is the YAML alone and image.pgm is a
// small valid map, so that mutations of the YAML keep reaching the image's interpretation.
#include <cstdint>

#include "fuzz_support.hpp"
#include "maps/ros_map.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

using namespace formsim;

namespace {

constexpr std::string_view kSeparator = "\n#PGM\n";

// 8 x 6 cells, free inside a wall ring (P5, maxval 255).
std::string smallPgm() {
  std::string p = "P5\n8 6\n255\n";
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 8; ++c) p += (r == 0 || r == 5 || c == 0 || c == 7) ? '\0' : '\xfe';
  return p;
}

// One robot with a laser and AMCL (few particles, to keep executions fast) in the fuzzed map.
constexpr const char* kScenario = R"(name: fuzz_map
seed: 1
duration: 1
world:
  map: map.yaml
robots:
  solo:
    start: [0.2, 0.15, 0.0]
    localization: amcl
    laser: {beams: 31}
    amcl: {min_particles: 20, max_particles: 50, max_beams: 10}
    path: {type: line, length: 1.0}
    controller: {type: giovanni, speed: 0.3}
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::asText(data, size);
  static const fuzz::fs::path dir = [] {
    const fuzz::fs::path d = fuzz::workDir() / "map";
    fuzz::fs::create_directories(d);
    fuzz::writeFile(d / "scenario.yaml", kScenario);
    return d;
  }();
  const std::size_t cut = text.find(kSeparator);
  if (cut == text.npos) {
    fuzz::writeFile(dir / "map.yaml", text);
    fuzz::writeFile(dir / "image.pgm", smallPgm());
  } else {
    fuzz::writeFile(dir / "map.yaml", text.substr(0, cut));
    fuzz::writeFile(dir / "image.pgm", text.substr(cut + kSeparator.size()));
  }
  fuzz::expectConfigErrors("readPgm", [&] { (void)readPgm((dir / "image.pgm").string()); });
  bool loaded = false;
  fuzz::expectConfigErrors("loadRosMap", [&] {
    (void)loadRosMap((dir / "map.yaml").string());
    loaded = true;
  });
  if (!loaded) return 0;
  fuzz::expectConfigErrors("scenario in the map", [&] {
    ControllerRegistry registry = builtinControllers();
    const ScenarioSpec spec = loadScenario((dir / "scenario.yaml").string(), {}, registry);
    Simulation sim(spec, registry);
    for (int i = 0; i < 3 && !sim.done(); ++i) sim.step();
  });
  return 0;
}
