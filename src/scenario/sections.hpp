// The scenario's own sections (physics, record, metrics, world) as structs with schemas, and the
// table of every section `formsim list` prints. Parameters of components (body, encoders, laser,
// AMCL, paths, links, controllers) are described beside their structs.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "core/schema.hpp"
#include "sim/spec.hpp"

namespace formsim {

struct PhysicsSection {
  double rate = 100.0;           ///< Hz; one tick is 1/rate s
  bool robot_collisions = true;  ///< false: robots pass through each other
  bool step_every_body = false;  ///< true: no free flight (PhysicsWorld::step)
  int velocity_iterations = 8;   ///< Box2D's velocity solver iterations a step (Box2D: 8)
  int position_iterations = 3;   ///< Box2D's position solver iterations a step (Box2D: 3)
  bool continuous = true;        ///< Box2D's continuous collision (time of impact) for robots
  static const Schema<PhysicsSection>& schema();
};

struct RecordSection {
  int every = 1;  ///< ticks between recorded samples
  static const Schema<RecordSection>& schema();
};

struct MetricsSection {
  double steady_after = -1.0;  ///< s; < 0: from the first entry into the band
  static const Schema<MetricsSection>& schema();
};

/// `world.map`: a ROS map YAML, relative to the scenario file.
struct WorldMapSection {
  std::string map;
  static const Schema<WorldMapSection>& schema();
};

const Schema<WorldSpec::Box>& boxSchema();
const Schema<WorldSpec::Wall>& wallSchema();

/// `p` relative to the scenario file's folder (absolute paths unchanged).
std::string resolveRelative(const std::string& scenario_file, const std::string& p);

/// A path generator: its `type` name, its parameters and how it makes the path from them
/// (`scenario_file` resolves relative file names; errors go through params.error).
struct PathKindInfo {
  std::string type;
  std::string description;
  std::vector<ParamSpec> params;
  std::function<Path(const ParamSet& params, const std::string& scenario_file)> make;
};
/// The path types in the order `path.type` lists them; the resampling key comes last.
std::vector<PathKindInfo> pathKinds();

/// Every section `formsim list <what>` knows, by `what`: controllers (from `registry`), laser,
/// amcl, body, encoders, paths, network, world, physics, record, metrics.
std::vector<std::string> listSections();
std::vector<SectionInfo> sectionInfo(const std::string& what, const ControllerRegistry& registry);

}  // namespace formsim
