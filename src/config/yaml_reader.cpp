#include "config/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace formsim {

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

// The shortest text that reads back as exactly v (std::to_chars), so resolved scenarios say
// 0.3, not 0.29999999999999999.
std::string exactText(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::vector<std::string> texts(const std::vector<double>& v) {
  std::vector<std::string> t;
  t.reserve(v.size());
  for (const double x : v) t.push_back(exactText(x));
  return t;
}

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

int yaml::lineOf(const YAML::Node& n) {
  if (!n.IsDefined()) return 0;
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

std::string YamlSource::overrideOf(const std::string& key) const {
  for (std::string k = key; !k.empty(); k = k.substr(0, k.rfind('.'))) {
    if (overridden.count(k)) return k;
    if (k.find('.') == std::string::npos) break;
  }
  return "";
}

ConfigError YamlSource::setError(const std::string& set_key, const std::string& key,
                                 const std::string& message) const {
  const auto line = overridden_lines.find(set_key);
  const std::string where =
      line == overridden_lines.end()
          ? ""
          : " (--set " + set_key + " replaced " + file + ":" + std::to_string(line->second) + ")";
  return ConfigError("--set", 0, key, message + where);
}

ConfigError YamlSource::error(const std::string& key, const YAML::Node& node,
                              const std::string& message) const {
  // A key set (or one of its parents set) on the command line is reported as such.
  if (const std::string set_key = overrideOf(key); !set_key.empty())
    return setError(set_key, key, message);
  return ConfigError(file, yaml::lineOf(node), key, message);
}

std::string inputFileProblem(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) return "not found";
  if (std::filesystem::is_directory(st)) return "is a directory, not a file";
  if (!std::filesystem::is_regular_file(st) && !std::filesystem::is_fifo(st) &&
      !std::filesystem::is_character_file(st))
    return "is not a regular file";
  return "";
}

namespace {

// The walk of checkDuplicateKeys. Aliases make a YAML document a graph, not a tree: an alias
// inside the anchor it names (`a: &x {b: *x}`) is a cycle, and aliases of aliases can expand a
// few lines into billions of values. Both are bad input, found here before anything else walks
// the document (the readers, the resolved-scenario writer) and would recurse forever.
struct KeyWalk {
  const std::string& file;
  std::string root;
  // The key of the node being walked, as components: a map key or a list index. The dotted
  // key is spelled out only for a message: building it for every node made a document of
  // millions of values slow to check.
  struct Part {
    const std::string* name;  // null for a list index
    std::size_t index;
  };
  std::vector<Part> parts;
  std::vector<YAML::Node> ancestors;  // the maps and lists that contain the node
  std::size_t visited = 0;
  static constexpr std::size_t kMaxDepth = 64;
  static constexpr std::size_t kMaxValues = 2'000'000;

  std::string key() const {
    std::string k = root;
    for (const Part& p : parts) {
      if (p.name == nullptr) {
        k += "[" + std::to_string(p.index) + "]";
      } else {
        if (!k.empty()) k += ".";
        k += *p.name;
      }
    }
    return k;
  }
  ConfigError error(const YAML::Node& node, const std::string& message) const {
    return ConfigError(file, file == "--set" ? 0 : yaml::lineOf(node), key(), message);
  }

  // A map or list already walked whole, by its position in the text: an alias is the very
  // node its anchor made, so the values under it are checked once, not at every alias (a fuzzed
  // document of a few aliases took seconds here). Its totals let a revisit count as the walk
  // would, and where that would cross a bound the revisit walks it again, so the error is the
  // one the whole walk gives, at the same key and line.
  struct Walked {
    YAML::Node node;
    std::size_t values;  // the values the walk of it visits, itself included
    std::size_t levels;  // it and the maps and lists nested in it, on the deepest chain
  };
  std::unordered_map<int, Walked> walked;

  // Returns the node's levels (0 for a scalar).
  std::size_t walk(const YAML::Node& node) {
    const std::size_t before = visited;
    if (++visited > kMaxValues)
      throw error(node, "expands to more than " + std::to_string(kMaxValues) +
                            " values (aliases of aliases?)");
    if (!node.IsSequence() && !node.IsMap()) return 0;
    // Only a map or a list can contain itself.
    for (const YAML::Node& a : ancestors)
      if (a.is(node))
        throw error(node, "the value contains itself (an alias inside the anchor it names)");
    if (ancestors.size() >= kMaxDepth)
      throw error(node, "nested more than " + std::to_string(kMaxDepth) + " levels deep");
    const int pos = node.Mark().pos;
    if (const auto it = walked.find(pos); it != walked.end() && it->second.node.is(node) &&
                                          before + it->second.values <= kMaxValues &&
                                          ancestors.size() + it->second.levels <= kMaxDepth) {
      visited = before + it->second.values;
      return it->second.levels;
    }
    ancestors.push_back(node);
    std::size_t below = 0;
    if (node.IsSequence()) {
      // By iterator: node[i] copies the document's shared memory holder four times a call.
      std::size_t i = 0;
      for (const YAML::Node& item : node) {
        parts.push_back({nullptr, i++});
        below = std::max(below, walk(item));
        parts.pop_back();
      }
    } else {
      checkMap(node, below);
    }
    ancestors.pop_back();
    if (pos >= 0) walked.insert_or_assign(pos, Walked{node, visited - before, below + 1});
    return below + 1;
  }

  void checkMap(const YAML::Node& node, std::size_t& below) {
    // yaml-cpp keeps every pair of a map but lookups find the first, so a repeated key would
    // silently lose its later value. Sorting the keys once keeps this O(n log n) for a map
    // with thousands of robots.
    std::vector<std::pair<const std::string*, int>> keys;
    static const std::string kNoName;
    for (const auto& kv : node) {
      const std::string* k = kv.first.IsScalar() ? &kv.first.Scalar() : &kNoName;
      keys.emplace_back(k, yaml::lineOf(kv.first));
      parts.push_back({k, 0});
      below = std::max(below, walk(kv.second));
      parts.pop_back();
    }
    std::stable_sort(keys.begin(), keys.end(),
                     [](const auto& a, const auto& b) { return *a.first < *b.first; });
    for (std::size_t i = 1; i < keys.size(); ++i)
      if (*keys[i].first == *keys[i - 1].first) {
        const auto& [first, second] = std::minmax(keys[i - 1].second, keys[i].second);
        // A --set value has no lines of its own.
        const bool has_lines = file != "--set";
        std::ostringstream message;
        message << "duplicate key: ";
        if (has_lines) message << "also given at line " << first << " ";
        message << "(YAML would silently keep only the first)";
        parts.push_back({keys[i].first, 0});
        const std::string k = key();
        parts.pop_back();
        throw ConfigError(file, has_lines ? second : 0, k, message.str());
      }
  }
};

}  // namespace

void yaml::checkDuplicateKeys(const YAML::Node& node, const std::string& file,
                              const std::string& key) {
  KeyWalk walk{file, key, {}, {}, 0, {}};
  walk.walk(node);
}

namespace {

// What every YAML map file is checked for once it is parsed, from a file or from text.
YAML::Node checkedMap(YAML::Node root, const std::string& file, const std::string& what) {
  if (!root.IsMap())
    throw ConfigError(file, 1, "", "the top level of a " + what + " file must be a YAML map");
  yaml::checkDuplicateKeys(root, file, "");
  return root;
}

}  // namespace

YAML::Node loadYamlMap(const std::string& file, const std::string& what) {
  if (const std::string problem = inputFileProblem(file); !problem.empty())
    throw ConfigError(file, 0, "", std::string(what).append(" file ").append(problem));
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, 0, "", std::string("cannot read: ") + e.what());
  }
  return checkedMap(root, file, what);
}

YAML::Node parseYamlMap(const std::string& text, const std::string& file, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, 0, "", std::string("cannot read: ") + e.what());
  }
  return checkedMap(root, file, what);
}

}  // namespace formsim

namespace formsim::yaml {
struct MarkCopy;
}

// yaml-cpp offers no public way to give a node a position: Node's only setter is private, and
// Node befriends every specialisation of its conversion helper as_if. This one, for a type of
// our own, does that one thing and nothing else.
template <>
struct YAML::as_if<formsim::yaml::MarkCopy, void> {
  static void copy(const YAML::Node& from, const YAML::Node& to) {
    if (to.m_pNode != nullptr) to.m_pNode->set_mark(from.Mark());
  }
};

namespace formsim {

namespace {

// `to` is YAML::Clone(from): the same shape, walked in step. An alias is walked at each of
// its uses; checkDuplicateKeys has already bounded the values a document expands to.
void copyMarks(const YAML::Node& from, const YAML::Node& to) {
  YAML::as_if<yaml::MarkCopy, void>::copy(from, to);
  if (from.IsSequence()) {
    auto t = to.begin();
    for (auto f = from.begin(); f != from.end(); ++f, ++t) copyMarks(*f, *t);
  } else if (from.IsMap()) {
    auto t = to.begin();
    for (auto f = from.begin(); f != from.end(); ++f, ++t) {
      copyMarks(f->first, t->first);
      copyMarks(f->second, t->second);
    }
  }
}

}  // namespace

YAML::Node copyWithMarks(const YAML::Node& node) {
  const YAML::Node copy = YAML::Clone(node);
  copyMarks(node, copy);
  return copy;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

MapReader::MapReader(std::shared_ptr<const YamlSource> source, YAML::Node node, std::string key,
                     ResolvedMap out)
    : source_(std::move(source)), node_(node), key_(std::move(key)), out_(std::move(out)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
    throw source_->error(key_, node_, "expected a map, got " + show(node_));
}

std::string MapReader::keyOf(const std::string& name) const {
  return key_.empty() ? name : key_ + "." + name;
}

YAML::Node MapReader::child(const std::string& name) const {
  const YAML::Node& n = node_;
  if (!n.IsDefined() || !n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  if (!indexed_) {
    index_.reserve(n.size());
    for (const auto& kv : n)
      if (kv.first.IsScalar()) index_.emplace_back(kv.first.Scalar(), kv.second);
    indexed_ = true;
  }
  // The first entry of that key, as yaml-cpp's lookup gives (duplicates are refused anyway).
  for (const auto& [key, value] : index_)
    if (key == name) return value;
  return YAML::Node(YAML::NodeType::Undefined);
}

bool MapReader::has(const std::string& name) const {
  const YAML::Node c = child(name);
  return c.IsDefined() && !c.IsNull();
}

ConfigError MapReader::error(const std::string& name, const std::string& message) const {
  const YAML::Node c = child(name);
  return source_->error(keyOf(name), c.IsDefined() ? c : node_, message);
}

ConfigError MapReader::keyError(const std::string& name, const std::string& message) const {
  if (node_.IsDefined() && node_.IsMap())
    for (const auto& kv : node_)
      if (kv.first.IsScalar() && kv.first.Scalar() == name)
        return source_->error(keyOf(name), kv.first, message);
  return error(name, message);
}

namespace {

// A plain decimal number (-?D+(.D+)?([eE][+-]?D+)?, e.g. "-12", "0.58", "1e-06") read with
// from_chars: the value yaml-cpp's stream conversion gives, since both round correctly, without
// building a stringstream per number. Anything else (".5", "+1", ".inf", out of range) is left
// to yaml-cpp.
std::optional<double> plainDecimal(const std::string& s) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > from;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (!digits()) return std::nullopt;
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits()) return std::nullopt;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return std::nullopt;
  }
  if (i != s.size()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

double MapReader::toNumber(const std::string& name, const YAML::Node& n) const {
  if (!n.IsScalar()) throw source_->error(keyOf(name), n, "expected a number, got " + show(n));
  if (const std::optional<double> fast = plainDecimal(n.Scalar())) return *fast;
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw source_->error(keyOf(name), n, "expected a number, got " + show(n));
  }
  if (!std::isfinite(v)) throw source_->error(keyOf(name), n, "must be finite, got " + show(n));
  return v;
}

void MapReader::checkRange(const std::string& name, const YAML::Node& n, double v, double min,
                           double max) const {
  if (v < min || v > max)
    throw source_->error(
        keyOf(name), n,
        "out of range: must be in [" + fmt(min) + ", " + fmt(max) + "], got " + fmt(v));
}

double MapReader::number(const std::string& name, double def, double min, double max) {
  known_.push_back(name);
  const YAML::Node c = child(name);
  double v = def;
  if (c.IsDefined() && !c.IsNull()) {
    v = toNumber(name, c);
    checkRange(name, c, v, min, max);
  }
  out_.putScalar(name, exactText(v), true);
  return v;
}

double MapReader::requiredNumber(const std::string& name, double min, double max) {
  if (!has(name)) throw error(name, "missing required number");
  return number(name, 0.0, min, max);
}

long MapReader::integer(const std::string& name, long def, long min, long max) {
  known_.push_back(name);
  const YAML::Node c = child(name);
  long v = def;
  if (c.IsDefined() && !c.IsNull()) {
    const double d = toNumber(name, c);
    if (d != std::floor(d))
      throw source_->error(keyOf(name), c, "expected an integer, got " + show(c));
    checkRange(name, c, d, static_cast<double>(min), static_cast<double>(max));
    v = static_cast<long>(d);
  }
  // The decimal text yaml-cpp's own conversion writes, without the stringstream it builds.
  out_.putScalar(name, std::to_string(v), true);
  return v;
}

bool MapReader::boolean(const std::string& name, bool def) {
  known_.push_back(name);
  const YAML::Node c = child(name);
  bool v = def;
  if (c.IsDefined() && !c.IsNull()) {
    try {
      if (!c.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
      v = c.as<bool>();
    } catch (const YAML::Exception&) {
      throw source_->error(keyOf(name), c, "expected true or false, got " + show(c));
    }
  }
  out_.putScalar(name, v ? "true" : "false", true);  // yaml-cpp's own spelling
  return v;
}

std::string MapReader::text(const std::string& name, const std::string& def) {
  known_.push_back(name);
  const YAML::Node c = child(name);
  std::string v = def;
  if (c.IsDefined() && !c.IsNull()) {
    if (!c.IsScalar()) throw source_->error(keyOf(name), c, "expected a string, got " + show(c));
    v = c.Scalar();
  }
  out_.putScalar(name, v, true);
  return v;
}

std::string MapReader::choice(const std::string& name, const std::string& def,
                              const std::vector<std::string>& choices) {
  const std::string v = text(name, def);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    const std::string hint = didYouMean(v, choices);
    throw error(name, "'" + v + "' is not one of: " + list +
                          (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  return v;
}

std::vector<double> MapReader::numbers(const std::string& name, std::size_t size) {
  known_.push_back(name);
  const YAML::Node c = child(name);
  if (!c.IsDefined() || c.IsNull()) throw error(name, "missing required list of numbers");
  if (!c.IsSequence() || (size && c.size() != size))
    throw source_->error(keyOf(name), c,
                         "expected a list of " + (size ? std::to_string(size) + " " : "") +
                             "numbers, got " + show(c));
  std::vector<double> v;
  for (const YAML::Node& x : c) v.push_back(toNumber(name, x));
  out_.putList(name, texts(v), true, true);
  return v;
}

Vec2 MapReader::vec2(const std::string& name, const Vec2& def) {
  if (!has(name)) {
    known_.push_back(name);
    out_.putList(name, {exactText(def.x()), exactText(def.y())}, true, true);
    return def;
  }
  const std::vector<double> v = numbers(name, 2);
  return {v[0], v[1]};
}

Pose2 MapReader::pose(const std::string& name, double xy_bound, double angle_bound) {
  const std::vector<double> v = numbers(name, 3);
  const YAML::Node c = child(name);
  for (std::size_t i = 0; i < 3; ++i) {
    const double bound = i < 2 ? xy_bound : angle_bound;
    checkRange(name, c[i], v[i], -bound, bound);
  }
  return {v[0], v[1], v[2]};
}

std::vector<Vec2> MapReader::points(const std::string& name, std::size_t min_points) {
  known_.push_back(name);
  const YAML::Node c = child(name);
  if (!c.IsDefined() || !c.IsSequence() || c.size() < min_points)
    throw error(name,
                "expected a list of at least " + std::to_string(min_points) + " [x, y] points");
  std::vector<Vec2> pts;
  std::vector<std::vector<std::string>> out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const YAML::Node p = c[i];
    if (!p.IsSequence() || p.size() != 2)
      throw source_->error(keyOf(name) + "[" + std::to_string(i) + "]", p,
                           "expected a point [x, y], got " + show(p));
    pts.emplace_back(toNumber(name, p[0]), toNumber(name, p[1]));
    out.push_back({exactText(pts.back().x()), exactText(pts.back().y())});
  }
  out_.putLists(name, out, true);
  return pts;
}

MapReader MapReader::map(const std::string& name) {
  known_.push_back(name);
  return MapReader(source_, child(name), keyOf(name), out_.putMap(name, true));
}

std::vector<std::pair<std::string, MapReader>> MapReader::entries(const std::string& name) {
  known_.push_back(name);
  ResolvedMap out = out_.putMap(name, true);
  std::vector<std::pair<std::string, MapReader>> items;
  const YAML::Node c = child(name);
  if (!c.IsDefined() || c.IsNull()) return items;
  if (!c.IsMap()) throw source_->error(keyOf(name), c, "expected a map, got " + show(c));
  for (const auto& kv : c) {
    const std::string k = kv.first.Scalar();
    // No lookup: the keys are distinct (checkDuplicateKeys).
    items.emplace_back(k,
                       MapReader(source_, kv.second, keyOf(name) + "." + k, out.putMap(k, false)));
  }
  return items;
}

std::vector<std::string> MapReader::keysOf(const std::string& name) const {
  std::vector<std::string> keys;
  const YAML::Node c = child(name);
  if (c.IsDefined() && c.IsMap())
    for (const auto& kv : c) keys.push_back(kv.first.Scalar());
  return keys;
}

std::vector<YAML::Node> MapReader::sequence(const std::string& name) {
  known_.push_back(name);
  const YAML::Node c = child(name);
  std::vector<YAML::Node> items;
  if (!c.IsDefined() || c.IsNull()) return items;
  if (!c.IsSequence()) throw source_->error(keyOf(name), c, "expected a list, got " + show(c));
  for (const YAML::Node& x : c) items.push_back(x);
  out_.putYaml(name, YAML::Clone(c), true);
  return items;
}

void MapReader::consume(const std::string& name) { known_.push_back(name); }

void MapReader::checkSpecRange(const ParamSpec& s, const YAML::Node& at, double v) const {
  if (s.inRange(v)) return;
  if (s.min_exclusive || s.max_exclusive)
    throw source_->error(keyOf(s.name), at,
                         "out of range: must be in " + s.rangeText() + ", got " + fmt(v));
  checkRange(s.name, at, v, s.min, s.max);
}

ParamValue MapReader::readValue(const ParamSpec& s) {
  ParamValue v = s.def;
  const YAML::Node c = child(s.name);
  v.line = c.IsDefined() ? yaml::lineOf(c) : 0;
  if (s.required && !has(s.name) && s.def.type != ParamType::kVector &&
      s.def.type != ParamType::kPoints)
    throw error(s.name, "missing required value");
  switch (s.def.type) {
    case ParamType::kNumber:
      v.number = number(s.name, s.def.number, -kInf, kInf);
      if (has(s.name)) checkSpecRange(s, c, v.number);
      break;
    case ParamType::kInteger:
      v.number = static_cast<double>(integer(s.name, static_cast<long>(s.def.number),
                                             static_cast<long>(std::max(s.min, -1e15)),
                                             static_cast<long>(std::min(s.max, 1e15))));
      break;
    case ParamType::kBool:
      v.flag = boolean(s.name, s.def.flag);
      break;
    case ParamType::kString:
      v.text = s.choices.empty() ? text(s.name, s.def.text) : choice(s.name, s.def.text, s.choices);
      break;
    case ParamType::kVector:
      v.vec = readVector(s);
      break;
    case ParamType::kPoints:
      v.vec = readPoints(s);
      break;
  }
  return v;
}

std::vector<double> MapReader::readVector(const ParamSpec& s) {
  if (!has(s.name) && !s.required) {
    known_.push_back(s.name);
    out_.putList(s.name, texts(s.def.vec), true, true);
    return s.def.vec;
  }
  const std::vector<double> v = numbers(s.name, s.vec_size);
  const YAML::Node c = child(s.name);
  for (std::size_t i = 0; i < v.size(); ++i) checkSpecRange(s, c[i], v[i]);
  return v;
}

std::vector<double> MapReader::readPoints(const ParamSpec& s) {
  std::vector<double> flat;
  if (!has(s.name) && !s.required) {
    known_.push_back(s.name);
    out_.putList(s.name, {}, false, true);
    return s.def.vec;
  }
  const std::vector<Vec2> pts = points(s.name, s.vec_size);
  const YAML::Node c = child(s.name);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    checkSpecRange(s, c[i][0], pts[i].x());
    checkSpecRange(s, c[i][1], pts[i].y());
    flat.push_back(pts[i].x());
    flat.push_back(pts[i].y());
  }
  return flat;
}

ParamSet MapReader::params(const std::vector<ParamSpec>& specs,
                           const std::set<std::string>& reserved) {
  ParamSet set(source_->file, key_);
  for (const ParamSpec& s : specs) set.set(s.name, readValue(s));
  for (const std::string& r : reserved) known_.push_back(r);
  return set;
}

void MapReader::finish(const std::vector<std::string>& extra_known) const {
  const YAML::Node& n = node_;
  if (!n.IsDefined() || !n.IsMap()) return;
  std::vector<std::string> known = known_;
  known.insert(known.end(), extra_known.begin(), extra_known.end());
  const std::set<std::string> lookup(known.begin(), known.end());
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (lookup.count(k)) continue;
    const std::string hint = didYouMean(k, known);
    std::vector<std::string> sorted = known;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    std::string list;
    for (const std::string& s : sorted) list += (list.empty() ? "" : ", ") + s;
    throw source_->error(keyOf(k), kv.first,
                         "unknown key" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                             "; valid keys here: " + list);
  }
}

}  // namespace formsim
