// The resolved tree: what a file's readers read, defaults included, in the order they read it.
// formsim keeps it in every file as YAML text (the resolved scenario) and hashes that text, so
// the text is byte for byte what yaml-cpp's emitter writes for the same tree.
//
// It holds only what writing it needs: scalars as their text, maps and lists of them, and
// subtrees copied from the input as they are, all in one arena per tree. As a yaml-cpp tree
// (a node, a memory holder and a set entry for every value, merged into the parent's on each
// insert) a 1,000-robot scenario's took 19 MB, three times its parsed input, and building it
// was most of the cost of reading a number.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace formsim {

/// The arena of a tree; node 0 is its top map. Every text (scalars and keys) is a span of one
/// string and every node and map entry 16 bytes: a 1,000-robot scenario's tree holds ~100,000
/// scalars, and with a std::string and two vectors a node (96 bytes) it was the largest block
/// of memory a run touched (9 MB), each page of it first zeroed by the kernel.
struct ResolvedTree {
  enum class Kind : std::uint8_t { kMap, kList, kFlowList, kScalar, kYaml };
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  struct Text {
    std::uint32_t at = 0, size = 0;  // in `chars`
  };
  struct Node {
    Kind kind = Kind::kMap;
    // kScalar: its text's span in `chars`; kList, kFlowList: the span of its items in `items`;
    // kMap: its first and last entries (kNone while empty) and how many; kYaml: `yaml`'s index.
    std::uint32_t a = kNone, b = kNone, count = 0;
  };
  struct Entry {
    Text key;
    std::uint32_t value = 0;     // a node
    std::uint32_t next = kNone;  // the map's next entry
  };
  std::string chars;
  std::vector<Node> nodes;
  std::vector<Entry> entries;
  std::vector<std::uint32_t> items;
  std::vector<YAML::Node> yaml;

  std::string_view text(Text t) const { return std::string_view(chars).substr(t.at, t.size); }
  std::string_view text(const Node& scalar) const { return text(Text{scalar.a, scalar.b}); }
};

/// A map of a resolved tree, or of none: a default one keeps nothing (a reader whose output no
/// one writes). A handle: copies refer to the same map.
class ResolvedMap {
 public:
  ResolvedMap() = default;
  /// The top map of a new tree.
  static ResolvedMap root();

  bool keeps() const { return tree_ != nullptr; }
  /// The number of entries.
  std::size_t size() const;

  // Each put gives `key` its value: in place of the value of an earlier entry of that key when
  // `may_exist` (a linear search), else as a new last entry.
  void putScalar(const std::string& key, std::string_view text, bool may_exist);
  /// A list of scalars, written [a, b] (flow) or as a block.
  void putList(const std::string& key, const std::vector<std::string>& items, bool flow,
               bool may_exist);
  /// A block list of flow lists (points [x, y]).
  void putLists(const std::string& key, const std::vector<std::vector<std::string>>& items,
                bool may_exist);
  /// A copy of input YAML, written as the emitter writes it.
  void putYaml(const std::string& key, YAML::Node copy, bool may_exist);
  /// A new empty map as the value of `key`, to be filled through the handle.
  ResolvedMap putMap(const std::string& key, bool may_exist);

  /// The same tree as yaml-cpp nodes (the map's entries in order, lists with their style);
  /// its text (writeYaml) is this map's.
  YAML::Node toYaml() const;

  /// For the writer (config/yaml_writer.hpp); only a map that keeps has a tree.
  const ResolvedTree& tree() const { return *tree_; }
  std::uint32_t index() const { return index_; }

 private:
  ResolvedMap(std::shared_ptr<ResolvedTree> tree, std::uint32_t index)
      : tree_(std::move(tree)), index_(index) {}
  // The entry of `key` (a new last one unless `may_exist` finds it), pointed at node `value`.
  void put(const std::string& key, std::uint32_t value, bool may_exist);

  std::shared_ptr<ResolvedTree> tree_;
  std::uint32_t index_ = 0;
};

}  // namespace formsim
