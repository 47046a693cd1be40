#include "config/yaml_writer.hpp"

#include <ostream>
#include <unordered_set>

namespace formsim {

namespace {

// Streamed by Emitter::WriteStreamable, which places a scalar like Write(std::string) does but
// writes it as it is. The conversion only lets the template's floating-point branch (NaN and
// infinity spelling) compile; it is never taken for a type that is not floating-point.
struct Verbatim {
  const std::string& text;
  explicit(false) operator double() const { return 0.0; }
};
std::ostream& operator<<(std::ostream& out, const Verbatim& v) { return out << v.text; }

bool nameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-' || c == '+';
}

// True only where yaml-cpp's emitter (0.7, ComputeStringFormat with the default manipulators)
// would choose a plain scalar and write the text unchanged: not a null word, at most 1,024
// characters (longer ones change the key format), only [A-Za-z0-9_.+-], so that no indicator,
// blank, ':', '#', flow character or non-ASCII byte is present, and not a lone '-'.
bool plainAsItIs(const std::string& s) {
  if (s.empty() || s.size() > 1024 || s == "null" || s == "Null" || s == "NULL") return false;
  if (s == "-") return false;
  for (const char c : s)
    if (!nameChar(c)) return false;
  return true;
}

// Whether the emitter would write the tree exactly as the walk below does: no node twice (an
// alias), no undefined node, no tag of its own. A node's identity is the address of its data
// (two distinct nodes sharing data count as one, which only sends a tree to the emitter).
bool walkable(const YAML::Node& n, std::unordered_set<const void*>& seen) {
  if (!n.IsDefined()) return false;
  const std::string& tag = n.Tag();
  if (!tag.empty() && tag != "?" && tag != "!") return false;
  if (!seen.insert(&tag).second) return false;
  if (n.IsMap()) {
    for (const auto& kv : n)
      if (!walkable(kv.first, seen) || !walkable(kv.second, seen)) return false;
  } else if (n.IsSequence()) {
    for (const YAML::Node& c : n)
      if (!walkable(c, seen)) return false;
  }
  return true;
}

// The calls yaml-cpp's EmitFromEvents makes for the events of a node (NodeEvents), in order.
void emit(YAML::Emitter& e, const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      e << YAML::Null;
      return;
    case YAML::NodeType::Scalar:
      if (plainAsItIs(n.Scalar()))
        e.WriteStreamable(Verbatim{n.Scalar()});
      else
        e << n.Scalar();
      return;
    case YAML::NodeType::Sequence:
    case YAML::NodeType::Map: {
      if (n.Style() == YAML::EmitterStyle::Block) e << YAML::Block;
      if (n.Style() == YAML::EmitterStyle::Flow) e << YAML::Flow;
      e.RestoreGlobalModifiedSettings();
      if (n.IsSequence()) {
        e << YAML::BeginSeq;
        for (const YAML::Node& c : n) emit(e, c);
        e << YAML::EndSeq;
      } else {
        e << YAML::BeginMap;
        for (const auto& kv : n) {
          e << YAML::Key;
          emit(e, kv.first);
          e << YAML::Value;
          emit(e, kv.second);
        }
        e << YAML::EndMap;
      }
      return;
    }
    case YAML::NodeType::Undefined:
      return;  // walkable() refused it
  }
}

}  // namespace

std::string writeYaml(const YAML::Node& node) {
  YAML::Emitter e;
  std::unordered_set<const void*> seen;
  if (walkable(node, seen))
    emit(e, node);
  else
    e << node;
  return e.c_str();
}

}  // namespace formsim
