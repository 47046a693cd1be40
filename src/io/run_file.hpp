// The run file: one scenario run as HDF5 (layout in docs/hdf5_layout.md), its writer and its
// reader side by side. A sweep's series parts are run groups in files of their own.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "io/scene_file.hpp"
#include "sim/result.hpp"
#include "sim/spec.hpp"

namespace formsim {

/// Writes `path` with writeAtomically. Throws ConfigError if `path` exists and `force` is false,
/// also when it appeared while the run was simulated (the result is then kept nowhere).
void writeRunFile(const std::string& path, const ScenarioSpec& spec, const RunResult& result,
                  bool force);

/// Refuses early (before simulating) a bad output path: checkOutputPath (io/output_path.hpp).
void checkWritable(const std::string& path, bool force);

/// Writes a run's datasets and metrics (compressed) and its /scene as the root of `path`, with
/// writeAtomically: a sweep's series part, later copied to the sweep file's /series/<index>.
void writeSeriesPart(const std::string& path, const Scene& scene, const RunResult& result);

/// What `formsim info` shows of a run file: its provenance and its metrics.
struct RunFileInfo {
  std::string formsim_version;
  std::string git_revision;
  std::string scenario_name;
  std::string scenario_file;
  std::string scenario_yaml;  ///< the resolved scenario
  std::optional<EndReason> end_reason;
  std::optional<std::uint64_t> seed;  ///< the root attribute
  std::uint64_t ticks = 0;
  double dt = 0.0;  ///< s
  /// The compiled scene (io/scene_file.hpp); absent in files written before it existed.
  std::optional<Scene> scene;
  /// Row counts of the optional series a robot keeps, absent when it keeps none.
  struct Recorded {
    std::optional<std::uint64_t> scans;             ///< scan_time
    std::optional<std::uint64_t> particle_samples;  ///< particle_time
    std::optional<std::uint64_t> particles;         ///< particle_weight: all clouds together
    std::optional<std::uint64_t> contact_begins;    ///< contact_time
    std::optional<std::uint64_t> waiting;           ///< waiting (one per record)
  };
  std::map<std::string, Recorded> recorded;  ///< robot -> its optional series
  /// robot -> metric -> value, both in name order.
  std::map<std::string, std::map<std::string, double>> metrics;
};

/// Reads a run file's root attributes (absent ones empty), /metrics and /scene. Throws
/// ConfigError when `path` is not a formsim run file, was written by a newer formsim, or holds
/// a /scene that is damaged or disagrees with its /robots, /metrics, seed or dt.
RunFileInfo readRunFile(const std::string& path);

/// The /scene under `root` (a run file's root, a series part's, a sweep's /series/<index>),
/// checked against the robots the run recorded there (its /robots and /metrics); nullopt when
/// it has none. Throws ConfigError naming `file` and the key.
std::optional<Scene> readRunScene(const h5::Handle& root, const std::string& file);

/// readRunScene of the run at `object` of `file` ("/" for a series part, "/series/<index>" in a
/// sweep file); its errors name it "FILE at /series/<index>".
std::optional<Scene> readSeriesScene(const std::string& file, const std::string& object);

/// Reads `path` as readRunFile does and then every object in it: what a child process does
/// with an untrusted run file (io/sandboxed_read.hpp) before formsim reads it for real.
void checkRunFile(const std::string& path);

/// The same for a sweep's series part (a run group at the root of a file of its own), its
/// /scene read and checked against its robots as readRunFile checks a run file's.
void checkSeriesPart(const std::string& path);

}  // namespace formsim
