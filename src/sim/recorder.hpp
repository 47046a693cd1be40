// The recorded time series of a run: every record_every ticks the state of each robot, and
// every scan a robot is asked to keep. Fed by the record phase with the same const view of the
// tick the metrics get.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "localization/motion_model.hpp"
#include "metrics/run_metrics.hpp"
#include "metrics/tick_view.hpp"
#include "sim/result.hpp"

namespace formsim {

/// Which optional series a robot has.
struct RobotRecordSetup {
  bool particles = false;             ///< AMCL's particle count
  std::vector<const char*> readings;  ///< sensor readings kept (e.g. "scan"), in series order
  bool formation = false;             ///< formation distance and optimal position
  /// Ticks between two of each reading, for reserve(); a reading without one: every tick.
  std::vector<std::uint64_t> reading_every;
  std::uint64_t particle_every = 0;  ///< ticks between two particle clouds kept; 0: none
  std::size_t max_particles = 0;     ///< the largest cloud, for reserve()
  bool events = false;               ///< contact begins and waiting flags
  /// The estimate is not the truth (odometry, AMCL): localisation and heading error are kept,
  /// as the localisation metrics are measured, only then.
  bool localized = false;
  /// Values in a row of each reading, for reserve(); a reading without one: reserve()'s value
  /// count of the robot.
  std::vector<std::size_t> reading_values = {};
};

/// A robot's AMCL particles as the record phase sees them: the particles of the last filter
/// update and the odometry motion since then (robot frame), which carries them to the record's
/// instant as it carries the estimate.
struct ParticleCloud {
  std::span<const Particle> particles;
  Pose2 motion;
};

class Recorder {
 public:
  Recorder(const std::vector<RobotRecordSetup>& robots, int record_every);

  /// Makes room for a run of `ticks` ticks (readings of `values` values each, e.g. beams), so
  /// that add() allocates nothing during the run.
  void reserve(std::uint64_t ticks, const std::vector<std::size_t>& values);
  /// One finished tick; the formation series read `metrics`, which must already hold it.
  /// `clouds` has one entry per robot (read only for robots that keep particle clouds).
  void add(const TickView& tick, const RunMetrics& metrics,
           std::span<const ParticleCloud> clouds = {});
  /// s, one per recorded sample.
  const std::vector<double>& time() const { return time_; }
  /// Appends the robot's series to `out.series`, in the order the run file and hash expect;
  /// the derived series (Series::derived) last.
  void write(std::size_t robot, RobotResult& out) const;
  /// The same, moving the series out: the robot's record is left empty.
  void take(std::size_t robot, RobotResult& out);

 private:
  struct Robot {
    RobotRecordSetup setup;
    Series truth{"truth", 3, {}}, odom{"odom", 3, {}}, estimate{"estimate", 3, {}},
        cmd{"cmd", 2, {}};
    Series particles{"particles", 1, {}};
    std::vector<Series> readings;  // per kept reading: its rows, then their times
    Series formation_distance{"formation_distance", 1, {}},
        formation_target{"formation_target", 2, {}};
    // Derived at each record, here and nowhere else: readers plot these, never recompute them.
    Series localization_error{"localization_error", 1, {}, true},
        heading_error{"heading_error", 1, {}, true};
    Series target_distance{"target_distance", 1, {}, true},
        distance_error{"distance_error", 1, {}, true};
    ParticleClouds clouds;
    std::vector<double> contact_time;
    std::vector<std::uint8_t> waiting;
  };
  void addRobot(Robot& r, const RobotTick& t, const TickView& tick, bool sample,
                const FormationMetrics* formation);
  static void addCloud(Robot& r, const ParticleCloud& cloud, double time);
  // write() and take(): R is const Robot& (copies) or Robot&& (moves).
  template <class R>
  static void fill(R&& r, RobotResult& out);

  std::vector<Robot> robots_;
  std::uint64_t record_every_;
  std::vector<double> time_;
};

}  // namespace formsim
