#include "io/metric_values.hpp"

#include <mutex>
#include <unordered_set>

namespace formsim {

const std::string* internMetricName(const std::string& name) {
  // Worker threads build rows concurrently. Elements of an unordered_set keep their address
  // across rehashing, so the pointers handed out stay valid.
  static std::mutex mutex;
  static std::unordered_set<std::string> names;
  const std::lock_guard<std::mutex> lock(mutex);
  return &*names.insert(name).first;
}

}  // namespace formsim
