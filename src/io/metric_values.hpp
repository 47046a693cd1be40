// A sweep row's metrics ("robot/metric" -> value) in about 16 bytes an entry: the names are
// interned once per process, the values kept in one sorted vector. A std::map<std::string,
// double> cost ~8 KB per row for ~70 metrics, which made a sweep's memory grow with its run
// count; this keeps it to ~1 KB.
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace formsim {

/// The one shared copy of `name` (thread-safe; the pointer stays valid for the process).
const std::string* internMetricName(const std::string& name);

class MetricValues {
  struct Entry {
    const std::string* key;
    double value;
  };

 public:
  /// What iteration and find() yield: `const auto& [name, value] = *it`.
  struct Item {
    const std::string& first;
    const double& second;
  };
  class const_iterator {
   public:
    explicit const_iterator(const Entry* e) : e_(e) {}
    Item operator*() const { return {*e_->key, e_->value}; }
    struct Arrow {
      Item item;
      const Item* operator->() const { return &item; }
    };
    Arrow operator->() const { return {**this}; }
    const_iterator& operator++() {
      ++e_;
      return *this;
    }
    bool operator==(const const_iterator& o) const { return e_ == o.e_; }
    bool operator!=(const const_iterator& o) const { return e_ != o.e_; }

   private:
    const Entry* e_;
  };

  /// The value of `name`, inserted as 0 when absent (like std::map).
  double& operator[](const std::string& name) {
    const auto it = lower(name);
    if (it != entries_.end() && *it->key == name) return it->value;
    return entries_.insert(it, Entry{internMetricName(name), 0.0})->value;
  }
  double at(const std::string& name) const {
    const const_iterator it = find(name);
    if (it == end()) throw std::out_of_range("no metric " + name);
    return (*it).second;
  }
  const_iterator find(const std::string& name) const {
    const auto it =
        std::lower_bound(entries_.begin(), entries_.end(), name,
                         [](const Entry& e, const std::string& n) { return *e.key < n; });
    return it != entries_.end() && *it->key == name ? const_iterator(&*it) : end();
  }
  const_iterator begin() const { return const_iterator(entries_.data()); }
  const_iterator end() const { return const_iterator(entries_.data() + entries_.size()); }
  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  void clear() { entries_.clear(); }

 private:
  std::vector<Entry>::iterator lower(const std::string& name) {
    return std::lower_bound(entries_.begin(), entries_.end(), name,
                            [](const Entry& e, const std::string& n) { return *e.key < n; });
  }
  std::vector<Entry> entries_;  // sorted by name
};

}  // namespace formsim
