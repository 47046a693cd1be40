// A simulated 2-D laser scanner (defaults: SICK LMS1xx, 270 degrees, 20 m) that casts on the
// occupancy grid and against other robots' rectangular footprints.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/params.hpp"
#include "core/pose.hpp"
#include "core/random.hpp"
#include "core/schema.hpp"
#include "maps/occupancy_map.hpp"
#include "maps/ray_cast.hpp"
#include "sensors/beam_mask.hpp"
#include "sensors/laser_scan.hpp"

namespace formsim {

struct LaserParams {
  double fov = 4.712389;       ///< field of view, rad (270 degrees, SICK LMS1xx)
  int beams = 271;             ///< beams across the field of view, first and last at +-fov/2
  double range_min = 0.05;     ///< m; true ranges below it read range_min
  double range_max = 20.0;     ///< m (LMS1xx: 20 m); no return reads range_max
  int every = 1;               ///< scan every k physics ticks (an integer rate divisor)
  Pose2 mount{0.2, 0.0, 0.0};  ///< sensor pose in the robot frame (m, m, rad)
  double noise_sigma = 0.0;    ///< Gaussian range noise standard deviation, m (typical 0.01)
  double dropout_prob = 0.0;   ///< per-beam probability of a max-range reading (no return)
  double short_prob = 0.0;     ///< per-beam probability of a short reading U[range_min, true]

  /// Cross-checks (range_min < range_max, dropout_prob + short_prob <= 1); throws
  /// at.error(key, ...) naming the offending key.
  void validate(const ParamSet& at) const;
  /// Names as the fields; the mount is the vector `mount` [x, y, yaw].
  static const Schema<LaserParams>& schema();
};

/// LaserParams::schema().specs().
std::vector<ParamSpec> laserParamSpecs();
/// LaserParams::schema().from(params): the values, validated.
LaserParams readLaserParams(const ParamSet& params);

/// Another robot as the laser sees it: an oriented rectangle centred on `pose`.
struct Footprint {
  Pose2 pose;           ///< centre and heading, world frame
  double length = 0.0;  ///< extent along the heading, m
  double width = 0.0;   ///< extent across it, m
};

/// A footprint prepared for the lasers that see it: the cosine and sine of its heading and its
/// bounding circle. A tick prepares each robot once, not once per laser that sees it (a robot
/// in a swarm is seen by dozens). One cache line each: a scan reads dozens of them in a run.
struct alignas(64) SeenBody {
  Vec2 centre{0.0, 0.0};
  double c = 1.0, s = 0.0;                     ///< cos, sin of the heading
  double half_length = 0.0, half_width = 0.0;  ///< m
  double radius2 = 0.0;                        ///< half diagonal squared, m^2
  double radius = 0.0;                         ///< half diagonal, m

  static SeenBody of(const Footprint& f);
};

/// The other robots as a scan is handed them: runs of prepared bodies, as a grid query gives
/// them, and one of them to leave out (the scanning robot's own, or null). Bodies beyond the
/// laser's reach may be among them: they cannot shorten a beam, and are dropped cheaply.
struct SeenBodies {
  std::span<const std::span<const SeenBody>> runs;
  const SeenBody* self = nullptr;
};

/// Distance along a ray (origin, unit direction) to an oriented rectangle, or +infinity if the
/// ray misses it or starts inside it.
double rayFootprintDistance(const Vec2& origin, const Vec2& dir, const Footprint& box);

/// One robot's laser. Scan k draws its noise from a stream seeded by (seed, k), so a scan that
/// nobody reads can be skipped (skipScan) without changing any later scan: a run gives the
/// same scans whether or not they are all computed or recorded.
class LaserScanner {
 public:
  LaserScanner(const LaserParams& params, const OccupancyMap& map, std::uint64_t seed);
  /// Shares a ray caster built once per map (every laser in a run, every run of a sweep).
  LaserScanner(const LaserParams& params, std::shared_ptr<const GridRayCaster> caster,
               std::uint64_t seed);

  /// Scans from the robot pose (world) with the other robots' bodies; reuses out's buffer.
  ///
  /// `read` (one entry per beam, or empty: all) names the beams the scan's consumers read.
  /// The others are not cast where that cannot change the read ones: a beam's noise draws
  /// depend on whether it returns, so this needs every beam from the sensor to return within
  /// range_max (GridRayCaster::hitBound: the sensor in a closed room smaller than the range).
  /// Such beams read NaN; the read beams are bit for bit those of a full scan. Elsewhere all
  /// beams are cast.
  void scanAmong(const Pose2& robot_pose, const SeenBodies& others, LaserScan& out,
                 std::span<const std::uint8_t> read = {});
  /// The same with the other robots in one run.
  void scan(const Pose2& robot_pose, std::span<const SeenBody> others, LaserScan& out,
            std::span<const std::uint8_t> read = {});
  /// The same from footprints, prepared here (for tests and tools; the tick prepares once).
  LaserScan scan(const Pose2& robot_pose, std::span<const Footprint> others = {});
  /// Counts a scan that is due but not needed, without casting it.
  void skipScan() { ++scans_; }
  /// Noise-free range of one beam (for tests and the beam model's checks).
  double trueRange(const Pose2& sensor_pose_world, double beam_angle,
                   std::span<const Footprint> others) const;

  const LaserParams& params() const { return params_; }
  const GridRayCaster& caster() const { return *caster_; }

 private:
  // The other robots' part of a scan: lowers out.ranges where a robot is nearer. `read` as
  // scan's when unread beams are skipped, else empty.
  void castRobots(const Vec2& sensor, double cw, double sw, const SeenBodies& others,
                  LaserScan& out, std::span<const std::uint8_t> read);
  // A body the cull kept: its centre relative to the sensor, and that offset's squared norm.
  struct InReach {
    const SeenBody* body;
    double rx, ry, rel2;
  };
  // The cull hands on the bodies in reach this many at a time (a buffer on the stack).
  static constexpr int kChunk = 64;
  // A body's (body, beam) pairs are written this many at a time whatever their count.
  static constexpr int kPairsUnrolled = 4;
  // castRobots for one chunk of bodies in reach, with the beams' directions in dir_x_, dir_y_.
  void castInReach(const Vec2& sensor, double cw, double sw, std::span<const InReach> bodies,
                   LaserScan& out, std::span<const std::uint8_t> read) const;
  // A scanner of at most this many beams finds those near a box by testing each (beamMask).
  static constexpr int kMaskedUpTo = kBeamMaskBits;
  // A relative margin, far above the rounding it covers, on the tangent length that decides
  // whether a beam passes near a box.
  static constexpr double kTangentSlack = 1e-9;

  LaserParams params_;
  std::shared_ptr<const GridRayCaster> caster_;
  std::uint64_t seed_;
  std::uint64_t scans_ = 0;  // scans taken or skipped so far
  RandomStream rng_;
  std::vector<double> cos_, sin_;      // beam directions in the sensor frame
  std::vector<double> dir_x_, dir_y_;  // scratch: one scan's beam directions in the world
};

}  // namespace formsim
