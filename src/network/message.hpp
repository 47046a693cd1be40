// A message between robots: a topic and a small payload of numbers. Controllers define their
// own topics; the leader's are kTopicPath, kTopicPosition and kTopicFinish.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace formsim {

inline constexpr const char* kTopicPath = "path";          ///< data: [x, y] next path point
inline constexpr const char* kTopicPosition = "position";  ///< data: [x, y, theta]
inline constexpr const char* kTopicFinish = "finish";      ///< data: [] the path is done

struct Message {
  std::string topic;
  std::string from;             ///< sending robot
  std::uint64_t sent_tick = 0;  ///< tick of the control step that sent it
  std::uint64_t seq = 0;        ///< per-sender sequence number, for ordering and loss checks
  std::vector<double> data;
};

}  // namespace formsim
