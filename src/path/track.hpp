// Distances along a track, thesis (3.1)-(3.4), and the offset-path construction of 3.3.1.
#pragma once

#include <cstddef>

#include "path/path.hpp"

namespace formsim {

/// (3.4): d = d_{F,i} + d_{L,F} + d_{j-1,L}: the follower to its target point i (3.3), the track
/// from point i to point j-1, the leader's last passed point (3.1), and on to the leader (3.2).
/// `last_passed` is j-1. When the follower's target lies beyond j-1 the middle term is negative,
/// so d still measures how far the leader is ahead along the track.
double trackDistance(const Path& track, const Vec2& follower, std::size_t follower_target,
                     const Vec2& leader, std::size_t last_passed);

/// Distance from `position` to the end of the track along it: to the target point, then the
/// remaining segments (the offset follower's distanceToPathEnd, computed as (3.4)).
double distanceToTrackEnd(const Path& track, const Vec2& position, std::size_t target);

/// Steps 2-6 of 3.3.1 with (3.6) corrected: theta = atan2 of the normed P_c - P_p; the
/// offset (x along the leader's direction of travel, y to its left) rotated by theta, added to
/// P_c. Returns false when P_c == P_p (no direction).
bool offsetPoint(const Vec2& previous, const Vec2& current, const Vec2& offset, Vec2* out);

}  // namespace formsim
