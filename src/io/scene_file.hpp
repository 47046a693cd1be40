// The /scene group: a run's compiled scene as data (docs/hdf5_layout.md, "The scene"), written
// into every run file and every sweep series part beside the run's datasets, as MuJoCo keeps
// its compiled model or a rosbag its latched /map and robot_description. The viewer, `formsim
// info` and the checks of untrusted files read it here; none of them runs the scenario loader
// or opens a map file to learn what a run looked like.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/h5.hpp"
#include "sim/spec.hpp"

namespace formsim {

/// The layout this build writes and the newest it reads: raised by a change an older reader
/// would misread.
inline constexpr std::uint64_t kSceneVersion = 1;

/// The compiled scene: what a scenario resolves to, less what only the loader needs (the YAML
/// text, warnings, paths of files read) and what the run's own datasets hold (each robot's
/// path is /robots/<name>/path).
struct Scene {
  std::string formsim_version;  ///< of the build that wrote it
  std::string name;             ///< the scenario's `name:`
  std::uint64_t seed = 1;
  double dt = 0.01;  ///< physics step, s
  std::uint64_t max_ticks = 0;
  int record_every = 1;  ///< ticks between records
  bool record_events = false;
  double steady_after = -1.0;  ///< s; < 0: from the first entry into the band
  /// Scenario order. `path` is empty: the run keeps it as a dataset of its own.
  std::vector<RobotSpec> robots;
  /// Boxes, walls, flags and the map grid itself; `map_file` is provenance only.
  WorldSpec world;
  LinkParams network;  ///< every leader -> follower link
  std::vector<ScenarioSpec::LinkOverride> links;
  std::vector<std::string> plugins;  ///< provenance only: a reader never loads them
};

/// The scene of `spec` (shares its map grid).
Scene sceneOf(const ScenarioSpec& spec);

/// Writes `scene` as the group `scene` under `parent` (a run file's root, a series part's).
/// The grid and every per-robot column are compressed.
void writeScene(const h5::Handle& parent, const Scene& scene);

/// Reads the group `scene` under `parent`; nullopt when there is none (a file written before
/// formsim had it). Throws ConfigError naming `file` and the key (`scene/robots/body/mass`)
/// when the group is damaged, misses a key, holds a value its schema refuses, or was written
/// by a newer formsim (scene_version or formsim_version).
std::optional<Scene> readScene(const h5::Handle& parent, const std::string& file);

/// Throws ConfigError naming `file` and `key` unless `names` (the robots a run's /robots or
/// /metrics holds) are exactly the scene's robots: a hand-edited file may have them disagree.
void checkSceneRobots(const Scene& scene, const std::vector<std::string>& names,
                      const std::string& file, const std::string& key);

/// True when `version` ("0.2.0") is newer than this build's (kVersion); false for text that is
/// no version (a file of an unreleased build says "unknown" elsewhere, never here).
bool newerThanThisBuild(const std::string& version);

}  // namespace formsim
