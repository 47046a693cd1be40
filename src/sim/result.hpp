// What a run produces: recorded time series and scalar metrics, as plain data for the writers.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/enum_names.hpp"
#include "metrics/tracking_metrics.hpp"

namespace formsim {

/// A recorded N x cols array, row-major.
struct Series {
  std::string name;
  std::size_t cols = 1;
  std::vector<double> data;
  /// A function of other recorded values (localization_error of truth and estimate, ...):
  /// written to the file, but not part of RunResult::hash, which fingerprints what the run did.
  bool derived = false;
  std::size_t rows() const { return cols ? data.size() / cols : 0; }
};

/// AMCL particle clouds: sample k is rows [offset[k], offset[k + 1]) of pose and weight (the
/// count changes with KLD sampling). Single precision: a cloud is for looking at, and it is by
/// far the largest thing a run keeps.
struct ParticleClouds {
  std::vector<double> time;           ///< s, one per sample
  std::vector<std::uint64_t> offset;  ///< samples + 1 entries, offset[0] = 0
  std::vector<float> pose;            ///< total x 3: x, y (m), theta (rad)
  std::vector<float> weight;          ///< total; they sum to 1 in each sample
  std::size_t samples() const { return time.size(); }
};

struct RobotResult {
  std::string name;
  std::map<std::string, std::string> attrs;    ///< controller, localization, leader, ...
  std::map<std::string, double> number_attrs;  ///< d_target, band, offset_x, offset_y
  std::vector<Series> series;                  ///< truth, odom, estimate, cmd, ...
  std::vector<double> path_xy;                 ///< the known path, M x 2, may be empty
  MetricMap metrics;
  // Opt-in series (record.events, amcl.record_particles), absent unless the scenario asks:
  // a run without them hashes and writes exactly as before they existed.
  std::optional<std::vector<double>> contact_time;   ///< s, one per contact begin
  std::optional<std::vector<std::uint8_t>> waiting;  ///< per record: 1 when held by a safety rule
  std::optional<ParticleClouds> particle_clouds;

  const Series* find(const std::string& series_name) const {
    for (const Series& s : series)
      if (s.name == series_name) return &s;
    return nullptr;
  }
};

/// Why a run stopped.
enum class EndReason {
  duration,  ///< the scenario's duration ran out
  finished,  ///< every controller reported finished
};

/// The one spelling of each end reason, indexed by EndReason; it is what run files store.
inline constexpr std::array<std::string_view, 2> kEndReasonNames = {"duration", "finished"};

constexpr std::string_view toString(EndReason r) { return enumName(kEndReasonNames, r); }
/// The end reason spelled `text`, or nullopt when it is none.
constexpr std::optional<EndReason> parseEndReason(std::string_view text) {
  return parseEnum<EndReason>(kEndReasonNames, text);
}
inline std::ostream& operator<<(std::ostream& os, EndReason r) { return os << toString(r); }

struct RunResult {
  std::vector<double> time;  ///< s
  std::vector<RobotResult> robots;
  std::uint64_t ticks = 0;
  EndReason end_reason = EndReason::duration;

  /// FNV-1a over every recorded value and metric, in a fixed order: the determinism fingerprint.
  /// Derived series (Series::derived) are left out: they add nothing a run could change on its
  /// own, and a new one must not move the golden hash or a baseline.
  std::uint64_t hash() const;
};

}  // namespace formsim
