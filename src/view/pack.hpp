// Packs a formsim run or sweep file into the JSON data block of a `formsim view` page
// (docs/viewer.md, "Data format"): provenance, world, each robot's series as typed arrays.
// The world and the robots' bodies and lasers come from each run's /scene (io/scene_file.hpp).
// Reads with the io/ readers and io/h5.hpp only; the caller has read the file in a child
// first (io/sandboxed_read.hpp), as for every untrusted file.
#pragma once

#include <cstddef>
#include <string>

namespace formsim::view {

/// Limits that keep a page small enough to open fast; the page states which were applied.
struct PackLimits {
  /// Frames x robots of pose samples kept: longer or larger runs are strided in time (a
  /// 1,000-robot 60 s run at 100 Hz keeps every 4th record).
  std::size_t max_pose_samples = 1'600'000;
  /// Robots with series panels, estimate ghosts, scans and particles; the rest are drawn only.
  std::size_t max_detailed_robots = 50;
  /// AMCL particles per drawn frame, evenly strided from the recorded set.
  std::size_t max_particles_per_frame = 300;
  /// Bytes (before base64) for scans and particles of the whole page, shared evenly by each
  /// detailed robot's scans and particles: what keeps a 65 s two-robot AMCL run with both
  /// recorded at 25 Hz under 5 MB. Scans and particle sets are strided in time to fit.
  std::size_t layer_bytes = 2'400'000;
  /// Particle frames kept per robot (evenly strided in time).
  std::size_t max_particle_frames = 1000;
  /// Scans kept per robot (evenly strided in time).
  std::size_t max_scans = 2000;
  /// Frames of one run at most, whatever the robot count (0: no cap beyond max_pose_samples).
  std::size_t max_frames = 0;
  /// Sweep pages embed the replays of at most this many series runs, each of at most
  /// series_frames frames (about 23 a second for a 65 s run): 40 two-robot runs in about 9 MB.
  std::size_t max_series_runs = 40;
  std::size_t series_frames = 1500;
};

/// The JSON of a run file's page. Throws ConfigError naming `path` when it is not a formsim
/// run file.
std::string packRunFile(const std::string& path, const PackLimits& limits = {});

/// The JSON of a sweep file's page: the /runs table and, when the sweep recorded series, the
/// replays of up to max_series_runs runs.
std::string packSweepFile(const std::string& path, const PackLimits& limits = {});

/// What a child process does with the input before formsim packs it (io/sandboxed_read.hpp):
/// the file's readers (readRunFile with its /scene, or readSweepFile and every series' /scene)
/// and every object of the file read whole - each reader that packing uses on the untrusted
/// bytes, without building the page. Throws ConfigError naming `path` (and the key) when it is
/// not a formsim run or sweep file or a /scene in it is bad.
void checkViewInput(const std::string& path);

}  // namespace formsim::view
