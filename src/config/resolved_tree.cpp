#include "config/resolved_tree.hpp"

#include <utility>

namespace formsim {

namespace {

using Kind = ResolvedTree::Kind;

std::uint32_t add(ResolvedTree& t, ResolvedTree::Node node) {
  // Indices are 32-bit: a tree that large (4 billion values) was never read from YAML.
  t.nodes.push_back(std::move(node));
  return static_cast<std::uint32_t>(t.nodes.size() - 1);
}

ResolvedTree::Node scalar(std::string text) {
  ResolvedTree::Node n;
  n.kind = Kind::kScalar;
  n.text = std::move(text);
  return n;
}

// A list of scalars, written [a, b] (flow) or as a block.
std::uint32_t addList(ResolvedTree& t, std::vector<std::string> items, bool flow) {
  ResolvedTree::Node list;
  list.kind = flow ? Kind::kFlowList : Kind::kList;
  list.items.reserve(items.size());
  for (std::string& item : items) list.items.push_back(add(t, scalar(std::move(item))));
  return add(t, std::move(list));
}

YAML::Node toYamlNode(const ResolvedTree& t, std::uint32_t i) {
  const ResolvedTree::Node& n = t.nodes[i];
  switch (n.kind) {
    case Kind::kScalar:
      return YAML::Node(n.text);
    case Kind::kYaml:
      return t.yaml[n.yaml];
    case Kind::kList:
    case Kind::kFlowList: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (const std::uint32_t c : n.items) seq.push_back(toYamlNode(t, c));
      if (n.kind == Kind::kFlowList) seq.SetStyle(YAML::EmitterStyle::Flow);
      return seq;
    }
    case Kind::kMap:
      break;
  }
  YAML::Node map(YAML::NodeType::Map);
  for (std::size_t k = 0; k < n.keys.size(); ++k)
    map.force_insert(n.keys[k], toYamlNode(t, n.items[k]));
  return map;
}

}  // namespace

ResolvedMap ResolvedMap::root() {
  auto tree = std::make_shared<ResolvedTree>();
  tree->nodes.emplace_back();
  return ResolvedMap(std::move(tree), 0);
}

std::size_t ResolvedMap::size() const { return tree_ ? tree_->nodes[index_].keys.size() : 0; }

void ResolvedMap::put(const std::string& key, std::uint32_t value, bool may_exist) {
  ResolvedTree::Node& map = tree_->nodes[index_];
  if (may_exist)
    for (std::size_t k = 0; k < map.keys.size(); ++k)
      if (map.keys[k] == key) {
        map.items[k] = value;  // the entry keeps its place; its old value is left unreferenced
        return;
      }
  map.keys.push_back(key);
  map.items.push_back(value);
}

void ResolvedMap::putScalar(const std::string& key, std::string text, bool may_exist) {
  if (!tree_) return;
  put(key, add(*tree_, scalar(std::move(text))), may_exist);
}

void ResolvedMap::putList(const std::string& key, std::vector<std::string> items, bool flow,
                          bool may_exist) {
  if (!tree_) return;
  put(key, addList(*tree_, std::move(items), flow), may_exist);
}

void ResolvedMap::putLists(const std::string& key,
                           const std::vector<std::vector<std::string>>& items, bool may_exist) {
  if (!tree_) return;
  ResolvedTree::Node list;
  list.kind = Kind::kList;
  for (const std::vector<std::string>& inner : items)
    list.items.push_back(addList(*tree_, inner, true));
  put(key, add(*tree_, std::move(list)), may_exist);
}

void ResolvedMap::putYaml(const std::string& key, YAML::Node copy, bool may_exist) {
  if (!tree_) return;
  ResolvedTree::Node n;
  n.kind = Kind::kYaml;
  n.yaml = static_cast<std::uint32_t>(tree_->yaml.size());
  tree_->yaml.push_back(std::move(copy));
  put(key, add(*tree_, std::move(n)), may_exist);
}

ResolvedMap ResolvedMap::putMap(const std::string& key, bool may_exist) {
  if (!tree_) return {};
  const std::uint32_t map = add(*tree_, ResolvedTree::Node{});
  put(key, map, may_exist);
  return ResolvedMap(tree_, map);
}

YAML::Node ResolvedMap::toYaml() const {
  if (!tree_) return YAML::Node(YAML::NodeType::Map);
  return toYamlNode(*tree_, index_);
}

}  // namespace formsim
