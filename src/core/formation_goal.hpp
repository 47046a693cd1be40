// The formation a follower tries to hold: declared by its controller, judged by the metrics
// from true poses. A value type of its own so that metrics need not include the controller
// interface.
#pragma once

#include "core/pose.hpp"

namespace formsim {

/// The formation a follower tries to hold. Controllers that are not followers declare none.
struct FormationGoal {
  enum class Kind { kAlongTrack, kOffset };
  Kind kind = Kind::kAlongTrack;
  double d_target = 0.0;       ///< m: along-track distance, or |offset|
  double band = 0.1;           ///< m: half-width of the band counted as "in formation"
  Vec2 offset = Vec2::Zero();  ///< kOffset: offset in the leader's path frame, m
};

}  // namespace formsim
