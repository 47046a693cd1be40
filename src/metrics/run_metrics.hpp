// Every metric of a run, fed once per tick by the record phase with a const view of the tick
// and written into each robot's result at the end. A new metric is an accumulator here and a
// line in add() and write(); the simulation does not change unless the metric needs a value
// the TickView does not carry yet.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/formation_goal.hpp"
#include "metrics/formation_metrics.hpp"
#include "metrics/localization_metrics.hpp"
#include "metrics/separation_metrics.hpp"
#include "metrics/tick_view.hpp"
#include "metrics/tracking_metrics.hpp"
#include "path/path.hpp"
#include "spatial/point_grid.hpp"

namespace formsim {

/// What one robot's metrics are told when the run is built.
struct RobotMetricsSetup {
  const Path* path = nullptr;  ///< the robot's known path; null: no path metrics
  bool localized = false;      ///< localisation error is measured (not for ground truth)
  bool confidence = false;     ///< the localizer judges itself (AMCL): time_to_localize, ...
  bool gated = false;          ///< localization.until_localized: time_to_act, ...
  int leader = -1;             ///< index of the robot it follows, -1 for none
  std::optional<FormationGoal> formation;     ///< followers that declare a formation
  const Path* formation_reference = nullptr;  ///< the path the formation is judged on
};

class RunMetrics {
 public:
  /// `steady_after` (s): when formation errors count as steady; < 0: from entering the band.
  RunMetrics(const std::vector<RobotMetricsSetup>& robots, double steady_after);

  /// Makes room for a run of `ticks` ticks: add() then allocates nothing.
  void reserve(std::size_t ticks);
  /// One finished tick; `tick.robots` in the order of the setups.
  void add(const TickView& tick);
  /// The robot's formation metrics, null if it holds no formation.
  const FormationMetrics* formation(std::size_t robot) const;
  /// Every metric of one robot.
  void write(std::size_t robot, MetricMap& out) const;

 private:
  struct Robot {
    int leader;
    TrackingMetrics tracking;
    std::optional<FormationMetrics> formation;
    std::optional<LocalizationMetrics> localization;
    std::optional<LocalizedTime> localized;
    std::optional<GateMetrics> gate;
    SeparationMetrics separation;
    double distance_travelled = 0.0;  // m, true poses
  };
  std::vector<Robot> robots_;
  std::vector<Vec2> positions_;  // scratch: true positions after the tick
  PointGrid grid_;               // over positions_, for the separations
};

}  // namespace formsim
