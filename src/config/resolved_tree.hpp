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
#include <vector>

namespace formsim {

/// The arena of a tree; node 0 is its top map.
struct ResolvedTree {
  enum class Kind : std::uint8_t { kMap, kList, kFlowList, kScalar, kYaml };
  struct Node {
    Kind kind = Kind::kMap;
    std::string text;                  // kScalar: the scalar's text
    std::vector<std::string> keys;     // kMap: the entries' keys, in order
    std::vector<std::uint32_t> items;  // kMap: the entries' values (beside keys); lists: items
    std::uint32_t yaml = 0;            // kYaml: the copy's index in `yaml`
  };
  std::vector<Node> nodes;
  std::vector<YAML::Node> yaml;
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
  void putScalar(const std::string& key, std::string text, bool may_exist);
  /// A list of scalars, written [a, b] (flow) or as a block.
  void putList(const std::string& key, std::vector<std::string> items, bool flow, bool may_exist);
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
