// The formation a follower tries to hold: declared by its controller, judged by the metrics
// from true poses. A value type of its own so that metrics need not include the controller
// interface.
#pragma once

#include <string>

#include "core/pose.hpp"
#include "core/schema.hpp"

namespace formsim {

/// The formation a follower tries to hold. Controllers that are not followers declare none.
struct FormationGoal {
  enum class Kind { kAlongTrack, kOffset };
  Kind kind = Kind::kAlongTrack;
  double d_target = 0.0;       ///< m: along-track distance, or |offset|
  double band = 0.1;           ///< m: half-width of the band counted as "in formation"
  Vec2 offset = Vec2::Zero();  ///< kOffset: offset in the leader's path frame, m
};

/// `robots.<name>.formation`: the formation formsim measures a follower against, given by the
/// scenario instead of its controller (which may declare none, as consensus does, or another).
/// The benchmark sets it on every follower, so that every controller is judged by one yardstick.
struct FormationSpec {
  std::string kind = "offset";
  Vec2 offset = Vec2(-1.0, 0.0);  ///< m, in the leader's path frame: [along, left]
  double along_track = 1.0;       ///< m
  double band = 0.1;              ///< m
  static const Schema<FormationSpec>& schema();
  void validate(const ParamSet& at) const;
  FormationGoal goal() const;
};

}  // namespace formsim
