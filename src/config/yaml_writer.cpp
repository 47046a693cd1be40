#include "config/yaml_writer.hpp"

#include <string_view>
#include <unordered_set>

namespace formsim {
namespace {

// A scalar's text that the emitter writes as it is, placed like every scalar (Write(std::string)
// would first run its format checks over it).
struct Verbatim {
  std::string_view text;
};

}  // namespace
}  // namespace formsim

// yaml-cpp's WriteStreamable places a scalar, streams the value into a std::stringstream made
// for it and writes that stream's text: a third of writing a swarm's resolved scenario went to
// making those streams. A Verbatim is its text already: placed the same way (PrepareNode,
// StartedScalar, as the template does), it goes to the emitter's stream directly. The bytes are
// the template's own (tests/unit/config: every file here and every scalar kind, against the
// emitter's writing of the same tree).
template <>
YAML::Emitter& YAML::Emitter::WriteStreamable<formsim::Verbatim>(formsim::Verbatim value) {
  if (!good()) return *this;
  PrepareNode(EmitterNodeType::Scalar);
  m_stream.write(value.text.data(), value.text.size());
  StartedScalar();
  return *this;
}

namespace formsim {

namespace {

bool nameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-' || c == '+';
}

// True only where yaml-cpp's emitter (0.7, ComputeStringFormat with the default manipulators)
// would choose a plain scalar and write the text unchanged: not a null word, at most 1,024
// characters (longer ones change the key format), only [A-Za-z0-9_.+-], so that no indicator,
// blank, ':', '#', flow character or non-ASCII byte is present, and not a lone '-'.
bool plainAsItIs(std::string_view s) {
  if (s.empty() || s.size() > 1024 || s == "null" || s == "Null" || s == "NULL") return false;
  if (s == "-") return false;
  for (const char c : s)
    if (!nameChar(c)) return false;
  return true;
}

// A scalar as the emitter writes it: as it is where it would be plain and unchanged.
void emitScalar(YAML::Emitter& e, std::string_view text) {
  if (plainAsItIs(text))
    e.WriteStreamable(Verbatim{text});
  else
    e << std::string(text);
}

// The calls yaml-cpp's EmitFromEvents makes for the events of a node (NodeEvents), in order.
// Returns false, having written a part, where the emitter would not write what this walk does:
// a node reached twice (an alias), an undefined node, a tag of its own. A node's identity is
// the address of its data (two distinct nodes sharing data count as one, which only sends a
// tree to the emitter).
bool emit(YAML::Emitter& e, const YAML::Node& n, std::unordered_set<const void*>& seen) {
  if (!n.IsDefined()) return false;
  const std::string& tag = n.Tag();
  if (!tag.empty() && tag != "?" && tag != "!") return false;
  if (!seen.insert(&tag).second) return false;
  switch (n.Type()) {
    case YAML::NodeType::Null:
      e << YAML::Null;
      return true;
    case YAML::NodeType::Scalar:
      emitScalar(e, n.Scalar());
      return true;
    case YAML::NodeType::Sequence:
    case YAML::NodeType::Map: {
      if (n.Style() == YAML::EmitterStyle::Block) e << YAML::Block;
      if (n.Style() == YAML::EmitterStyle::Flow) e << YAML::Flow;
      e.RestoreGlobalModifiedSettings();
      if (n.IsSequence()) {
        e << YAML::BeginSeq;
        for (const YAML::Node& c : n)
          if (!emit(e, c, seen)) return false;
        e << YAML::EndSeq;
      } else {
        e << YAML::BeginMap;
        for (const auto& kv : n) {
          e << YAML::Key;
          if (!emit(e, kv.first, seen)) return false;
          e << YAML::Value;
          if (!emit(e, kv.second, seen)) return false;
        }
        e << YAML::EndMap;
      }
      return true;
    }
    case YAML::NodeType::Undefined:
      break;
  }
  return false;
}

// The same calls for a resolved tree's node: its own nodes are never shared and carry no tag,
// so only a copy of input YAML inside it can make the walk give up.
bool emit(YAML::Emitter& e, const ResolvedTree& t, std::uint32_t i,
          std::unordered_set<const void*>& seen) {
  using Kind = ResolvedTree::Kind;
  const ResolvedTree::Node& n = t.nodes[i];
  switch (n.kind) {
    case Kind::kScalar:
      emitScalar(e, t.text(n));
      return true;
    case Kind::kYaml:
      return emit(e, t.yaml[n.a], seen);
    case Kind::kFlowList:
      e << YAML::Flow;
      [[fallthrough]];
    case Kind::kList:
      e.RestoreGlobalModifiedSettings();
      e << YAML::BeginSeq;
      for (std::uint32_t k = 0; k < n.b; ++k)
        if (!emit(e, t, t.items[n.a + k], seen)) return false;
      e << YAML::EndSeq;
      return true;
    case Kind::kMap:
      e.RestoreGlobalModifiedSettings();
      e << YAML::BeginMap;
      for (std::uint32_t k = n.a; k != ResolvedTree::kNone; k = t.entries[k].next) {
        e << YAML::Key;
        emitScalar(e, t.text(t.entries[k].key));
        e << YAML::Value;
        if (!emit(e, t, t.entries[k].value, seen)) return false;
      }
      e << YAML::EndMap;
      return true;
  }
  return false;
}

}  // namespace

std::string writeYaml(const ResolvedMap& map) {
  if (!map.keeps()) return writeYaml(YAML::Node(YAML::NodeType::Map));
  {
    YAML::Emitter e;
    std::unordered_set<const void*> seen;
    if (emit(e, map.tree(), map.index(), seen)) return e.c_str();
  }
  // A copy of input YAML with a node reached twice (an anchor and its alias): the emitter
  // writes the whole tree, as it did when the tree was yaml-cpp's.
  return writeYaml(map.toYaml());
}

std::string writeYaml(const YAML::Node& node) {
  {
    YAML::Emitter e;
    std::unordered_set<const void*> seen;
    if (emit(e, node, seen)) return e.c_str();
  }
  YAML::Emitter e;
  e << node;
  return e.c_str();
}

}  // namespace formsim
