#include "control/point_order.hpp"

#include <iterator>

namespace formsim {

Placement placePathPoint(const ReceivedPoints& received, std::size_t index,
                         std::size_t initial_size, std::size_t passed) {
  if (received.empty() || index > received.rbegin()->first) return {PointPlace::kAppend, {}, 0};
  const auto next = received.lower_bound(index);
  if (next != received.end() && next->first == index) return {PointPlace::kDuplicate, {}, 0};
  // The predecessor in leader order, if any: the track is rebuilt from right after it.
  Placement pl{PointPlace::kInsert, std::nullopt, initial_size};
  if (next != received.begin()) {
    const auto prev = std::prev(next);
    pl.after = prev->first;
    pl.keep = prev->second.track_size;
  }
  if (passed >= pl.keep) pl.place = PointPlace::kStale;
  return pl;
}

}  // namespace formsim
