#include "sim/series_catalog.hpp"

#include <array>

namespace formsim {

namespace {
// Names as the recorder (sim/recorder.cpp) and the run file writer (io/run_file.cpp) spell them.
constexpr std::array kSeries = {
    SeriesDescription{"time", "s", "time of each record: the end of tick k, (k + 1) * dt"},
    SeriesDescription{"truth", "m, m, rad", "true pose x, y, theta at each record", "time"},
    SeriesDescription{"odom", "m, m, rad", "wheel-odometry pose x, y, theta at each record",
                      "time"},
    SeriesDescription{"estimate", "m, m, rad",
                      "the robot's pose estimate x, y, theta at each record (truth, odometry, or "
                      "AMCL's correction composed with that instant's odometry)",
                      "time"},
    SeriesDescription{"cmd", "m/s, rad/s", "commanded v, omega held over the tick ending there",
                      "time"},
    SeriesDescription{"path", "m", "the robot's known path x, y (not time-indexed)"},
    SeriesDescription{"particles", "1", "AMCL's particle count at each record", "time"},
    SeriesDescription{"scan", "m", "every recorded scan's ranges, one row a scan", "scan_time"},
    SeriesDescription{"scan_time", "s", "the time of each scan: the start of its tick"},
    SeriesDescription{"formation_distance", "m",
                      "follower: (3.4) along-track or Euclidean distance d to its leader, from "
                      "true poses",
                      "time"},
    SeriesDescription{"formation_target", "m",
                      "follower: the optimal position x, y (d_target behind the leader on its "
                      "path, or the leader plus the rotated offset)",
                      "time"},
    SeriesDescription{"contact_time", "s", "the time of each contact begin"},
    SeriesDescription{"waiting", "1", "1 at the records where a safety rule held the robot",
                      "time"},
    SeriesDescription{"safety_filter", "1, m/s, rad/s",
                      "safety filter, every tick: state (0 passed, 1 changed, 2 braked) and the "
                      "controller's nominal v, omega",
                      "safety_filter_time"},
    SeriesDescription{"safety_filter_time", "s", "the start of each tick the safety filter ran"},
    SeriesDescription{"amcl_confidence", "m^2, m^2, m rad, m^2, m rad, rad^2, 1, 1, 1, 1, 1",
                      "AMCL, every filter update: the estimate's covariance xx, xy, x theta, yy, "
                      "y theta, theta theta (heaviest cluster), that cluster's weight, the "
                      "cluster count, the scan's per-beam likelihood at the estimate (fit), the "
                      "recovery signal max(0, 1 - w_fast / w_slow) (0 with "
                      "recovery off) and 1 when the localized rule holds",
                      "amcl_confidence_time"},
    SeriesDescription{"amcl_confidence_time", "s", "the start of each tick AMCL updated"},
    SeriesDescription{"localized", "1, 1, 1",
                      "localization.until_localized, at tick 0 and each change of the gate: its "
                      "state (0 acting, 1 localizing, 2 waiting for the formation, 3 "
                      "relocalizing after a kidnapping), 1 when AMCL's localized rule holds, and "
                      "the recovery signal",
                      "localized_time"},
    SeriesDescription{"localized_time", "s", "the start of each tick the gate changed"},
    SeriesDescription{"particle_time", "s", "the time of each kept particle cloud"},
    SeriesDescription{"particle_offset", "1",
                      "cloud k is rows [offset[k], offset[k + 1]) of particle_pose/weight"},
    SeriesDescription{"particle_pose", "m, m, rad", "each kept particle's x, y, theta"},
    SeriesDescription{"particle_weight", "1", "each kept particle's weight (a cloud sums to 1)"},
    SeriesDescription{
        "localization_error", "m",
        "derived, a robot that localises: |estimate - truth| of the position at each record",
        "time"},
    SeriesDescription{
        "heading_error", "rad",
        "derived, a robot that localises: estimate theta - truth theta at each record, wrapped "
        "to [-pi, pi)",
        "time"},
    SeriesDescription{
        "target_distance", "m",
        "derived, follower: |truth - formation_target| at each record, the (2.13) value "
        "the formation_error_* metrics accumulate",
        "time"},
    SeriesDescription{
        "distance_error", "m",
        "derived, follower: formation_distance - d_target at each record, the (3.5) value "
        "the distance_error_* metrics accumulate",
        "time"},
};
}  // namespace

const SeriesDescription* describeSeries(std::string_view name) {
  for (const SeriesDescription& s : kSeries)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace formsim
