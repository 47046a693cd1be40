#include "path/track.hpp"

#include <cmath>

namespace formsim {

double trackDistance(const Path& track, const Vec2& follower, std::size_t follower_target,
                     const Vec2& leader, std::size_t last_passed) {
  const double to_target = (track[follower_target] - follower).norm();  // (3.3)
  const double between =
      track.arcLengthAt(last_passed) - track.arcLengthAt(follower_target);  // (3.1)
  const double to_leader = (leader - track[last_passed]).norm();            // (3.2)
  return to_target + between + to_leader;
}

double distanceToTrackEnd(const Path& track, const Vec2& position, std::size_t target) {
  if (target >= track.size()) return 0.0;
  return (track[target] - position).norm() + track.length() - track.arcLengthAt(target);
}

bool offsetPoint(const Vec2& previous, const Vec2& current, const Vec2& offset, Vec2* out) {
  const Vec2 d = current - previous;
  const double n = d.norm();
  if (n <= 0.0) return false;
  const Vec2 u = d / n;                           // step 3: normed
  const double theta = std::atan2(u.y(), u.x());  // step 4: (3.6)
  *out = current + rotate(offset, theta);         // steps 5-6
  return true;
}

}  // namespace formsim
