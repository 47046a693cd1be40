// Ordering the leader's path points by the leader's point index. A link with jitter can deliver
// two points sent close together (the first two go out in one tick) in either order; a follower
// that paired or appended them in arrival order would build its track backwards there. Each
// follower keeps what it received keyed by the leader's index and decides here where a new point
// goes: after everything (the usual case), in place among the points already folded into its
// track, nowhere because it already has it, or nowhere because its place lies behind the
// follower. A lost point leaves a gap that the next point simply spans, as before.
#pragma once

#include <cstddef>
#include <optional>

#include "core/flat_map.hpp"
#include "core/pose.hpp"

namespace formsim {

/// A leader point as a follower holds it: where it is and how long the follower's own track was
/// right after the point was folded into it.
struct ReceivedPoint {
  Vec2 p = Vec2::Zero();
  std::size_t track_size = 0;
};

/// Leader point index -> the point, in leader order.
using ReceivedPoints = FlatMap<std::size_t, ReceivedPoint>;

enum class PointPlace {
  kAppend,     ///< newer than every received point: fold it in at the end
  kInsert,     ///< late: rebuild the track from the point before it
  kDuplicate,  ///< already received: ignore
  kStale,      ///< late, and the follower has already passed where it belongs: drop
};

struct Placement {
  PointPlace place = PointPlace::kAppend;
  /// For kInsert and kStale: the received point it follows; empty = before every received point.
  std::optional<std::size_t> after;
  /// For kInsert: the length the track keeps before the rebuild (the track size after `after`).
  std::size_t keep = 0;
};

/// Where point `index` goes. `initial_size` is the track's length before any leader point was
/// folded in; `passed` is the index of the last track point the follower passed. A late point
/// can be inserted while every track point after its predecessor's is still ahead of the
/// follower (passed < keep), so the rebuild never moves a point it has already driven past.
Placement placePathPoint(const ReceivedPoints& received, std::size_t index,
                         std::size_t initial_size, std::size_t passed);

}  // namespace formsim
