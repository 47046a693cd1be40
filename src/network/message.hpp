// A message between robots: a topic and a small payload of numbers. Controllers define their
// own topics; the leader's are kTopicPath, kTopicPosition and kTopicFinish.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace formsim {

inline constexpr const char* kTopicPath = "path";          ///< data: [x, y] next path point
inline constexpr const char* kTopicPosition = "position";  ///< data: [x, y, theta]
inline constexpr const char* kTopicFinish = "finish";      ///< data: [] the path is done

/// A message's numbers, stored in the message itself (up to kMaxValues): sending, queueing and
/// delivering a message then never touches the heap (issue 12: no allocation in the tick loop).
class MessageData {
 public:
  static constexpr std::size_t kMaxValues = 8;
  MessageData() = default;
  /// Throws std::length_error beyond kMaxValues values.
  MessageData(std::initializer_list<double> values) {
    for (double v : values) push_back(v);
  }
  void push_back(double v) {
    if (size_ == kMaxValues)
      throw std::length_error("a message holds at most 8 values (MessageData::kMaxValues)");
    values_[size_++] = v;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  double operator[](std::size_t i) const { return values_[i]; }
  double& operator[](std::size_t i) { return values_[i]; }
  const double* begin() const { return values_.data(); }
  const double* end() const { return values_.data() + size_; }
  bool operator==(const MessageData& o) const {
    return std::equal(begin(), end(), o.begin(), o.end());
  }

 private:
  std::array<double, kMaxValues> values_{};
  std::size_t size_ = 0;
};

struct Message {
  std::string topic;
  std::string from;             ///< sending robot
  std::uint64_t sent_tick = 0;  ///< tick of the control step that sent it
  std::uint64_t seq = 0;        ///< per-sender sequence number, for ordering and loss checks
  MessageData data;
};

}  // namespace formsim
