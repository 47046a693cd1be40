#include "config/resolved_tree.hpp"

#include <limits>
#include <stdexcept>
#include <utility>

namespace formsim {

namespace {

using Kind = ResolvedTree::Kind;

// Indices are 32-bit: the reader stops a document at 2 million values (yaml_reader.cpp).
std::uint32_t add(ResolvedTree& t, ResolvedTree::Node node) {
  t.nodes.push_back(node);
  return static_cast<std::uint32_t>(t.nodes.size() - 1);
}

ResolvedTree::Text addText(ResolvedTree& t, std::string_view text) {
  // Offsets are 32-bit too; no bound stops one long scalar, so this does, rather than wrap.
  if (text.size() > std::numeric_limits<std::uint32_t>::max() - t.chars.size())
    throw std::length_error("the resolved scenario would hold more than 4 GiB of text");
  const ResolvedTree::Text span{static_cast<std::uint32_t>(t.chars.size()),
                                static_cast<std::uint32_t>(text.size())};
  t.chars.append(text);
  return span;
}

std::uint32_t addScalar(ResolvedTree& t, std::string_view text) {
  const ResolvedTree::Text span = addText(t, text);
  return add(t, {Kind::kScalar, span.at, span.size});
}

// A list of the nodes `items`, made before it (a list of lists), its items kept side by side.
std::uint32_t addItems(ResolvedTree& t, Kind kind, const std::vector<std::uint32_t>& items) {
  const auto at = static_cast<std::uint32_t>(t.items.size());
  t.items.insert(t.items.end(), items.begin(), items.end());
  return add(t, {kind, at, static_cast<std::uint32_t>(items.size())});
}

// A list of scalars, written [a, b] (flow) or as a block. Making a scalar adds no item, so the
// list's items go side by side as they are made.
std::uint32_t addList(ResolvedTree& t, const std::vector<std::string>& items, bool flow) {
  const auto at = static_cast<std::uint32_t>(t.items.size());
  for (const std::string& item : items) t.items.push_back(addScalar(t, item));
  return add(t,
             {flow ? Kind::kFlowList : Kind::kList, at, static_cast<std::uint32_t>(items.size())});
}

YAML::Node toYamlNode(const ResolvedTree& t, std::uint32_t i) {
  const ResolvedTree::Node& n = t.nodes[i];
  switch (n.kind) {
    case Kind::kScalar:
      return YAML::Node(std::string(t.text(n)));
    case Kind::kYaml:
      return t.yaml[n.a];
    case Kind::kList:
    case Kind::kFlowList: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (std::uint32_t k = 0; k < n.b; ++k) seq.push_back(toYamlNode(t, t.items[n.a + k]));
      if (n.kind == Kind::kFlowList) seq.SetStyle(YAML::EmitterStyle::Flow);
      return seq;
    }
    case Kind::kMap:
      break;
  }
  YAML::Node map(YAML::NodeType::Map);
  for (std::uint32_t e = n.a; e != ResolvedTree::kNone; e = t.entries[e].next)
    map.force_insert(std::string(t.text(t.entries[e].key)), toYamlNode(t, t.entries[e].value));
  return map;
}

}  // namespace

ResolvedMap ResolvedMap::root() {
  auto tree = std::make_shared<ResolvedTree>();
  tree->nodes.emplace_back();
  return ResolvedMap(std::move(tree), 0);
}

std::size_t ResolvedMap::size() const { return tree_ ? tree_->nodes[index_].count : 0; }

void ResolvedMap::put(const std::string& key, std::uint32_t value, bool may_exist) {
  ResolvedTree& t = *tree_;
  if (may_exist)
    for (std::uint32_t e = t.nodes[index_].a; e != ResolvedTree::kNone; e = t.entries[e].next)
      if (t.text(t.entries[e].key) == key) {
        t.entries[e].value = value;  // the entry keeps its place; its old value is unreferenced
        return;
      }
  const auto entry = static_cast<std::uint32_t>(t.entries.size());
  t.entries.push_back({addText(t, key), value, ResolvedTree::kNone});
  ResolvedTree::Node& map = t.nodes[index_];
  (map.count == 0 ? map.a : t.entries[map.b].next) = entry;
  map.b = entry;
  ++map.count;
}

void ResolvedMap::putScalar(const std::string& key, std::string_view text, bool may_exist) {
  if (!tree_) return;
  put(key, addScalar(*tree_, text), may_exist);
}

void ResolvedMap::putList(const std::string& key, const std::vector<std::string>& items, bool flow,
                          bool may_exist) {
  if (!tree_) return;
  put(key, addList(*tree_, items, flow), may_exist);
}

void ResolvedMap::putLists(const std::string& key,
                           const std::vector<std::vector<std::string>>& items, bool may_exist) {
  if (!tree_) return;
  std::vector<std::uint32_t> lists;
  lists.reserve(items.size());
  for (const std::vector<std::string>& inner : items) lists.push_back(addList(*tree_, inner, true));
  put(key, addItems(*tree_, Kind::kList, lists), may_exist);
}

void ResolvedMap::putYaml(const std::string& key, YAML::Node copy, bool may_exist) {
  if (!tree_) return;
  const auto index = static_cast<std::uint32_t>(tree_->yaml.size());
  tree_->yaml.push_back(std::move(copy));
  put(key, add(*tree_, {Kind::kYaml, index}), may_exist);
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
