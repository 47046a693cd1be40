// An ordered map kept as a sorted vector: std::map's interface for what the followers use, with
// the entries in one block that keeps its capacity when cleared. The followers' maps grow at the
// end (a leader's points arrive in order, late ones are rare), so an insert is an append, and
// once reserve()d the control step allocates nothing (issue 12: none in the tick loop).
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace formsim {

template <typename Key, typename Value>
class FlatMap {
 public:
  using value_type = std::pair<Key, Value>;
  using iterator = typename std::vector<value_type>::iterator;
  using const_iterator = typename std::vector<value_type>::const_iterator;

  void reserve(std::size_t n) { items_.reserve(n); }
  void clear() { items_.clear(); }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }

  iterator begin() { return items_.begin(); }
  iterator end() { return items_.end(); }
  const_iterator begin() const { return items_.begin(); }
  const_iterator end() const { return items_.end(); }
  auto rbegin() const { return items_.rbegin(); }

  const_iterator lower_bound(const Key& k) const {
    return std::lower_bound(items_.begin(), items_.end(), k,
                            [](const value_type& v, const Key& key) { return v.first < key; });
  }
  iterator lower_bound(const Key& k) {
    return std::lower_bound(items_.begin(), items_.end(), k,
                            [](const value_type& v, const Key& key) { return v.first < key; });
  }
  const_iterator upper_bound(const Key& k) const {
    return std::upper_bound(items_.begin(), items_.end(), k,
                            [](const Key& key, const value_type& v) { return key < v.first; });
  }
  iterator upper_bound(const Key& k) {
    return std::upper_bound(items_.begin(), items_.end(), k,
                            [](const Key& key, const value_type& v) { return key < v.first; });
  }
  const_iterator find(const Key& k) const {
    const auto it = lower_bound(k);
    return it != items_.end() && it->first == k ? it : items_.end();
  }
  iterator find(const Key& k) {
    const auto it = lower_bound(k);
    return it != items_.end() && it->first == k ? it : items_.end();
  }
  std::size_t count(const Key& k) const { return find(k) != items_.end() ? 1 : 0; }
  const Value& at(const Key& k) const {
    const auto it = find(k);
    if (it == items_.end()) throw std::out_of_range("FlatMap::at: no such key");
    return it->second;
  }
  /// The value at k, inserted value-initialised if absent (an append when k is the largest).
  Value& operator[](const Key& k) {
    if (items_.empty() || items_.back().first < k) return items_.emplace_back(k, Value{}).second;
    const auto it = lower_bound(k);
    if (it != items_.end() && it->first == k) return it->second;
    return items_.insert(it, value_type(k, Value{}))->second;
  }
  iterator erase(const_iterator first, const_iterator last) { return items_.erase(first, last); }

 private:
  std::vector<value_type> items_;
};

}  // namespace formsim
