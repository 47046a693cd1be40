// Strict, position-aware reading of YAML maps. Every value read is checked for type and range,
// every key not read is an error with a "did you mean" suggestion, and every error names the
// file, the line and the full dotted key. What was read (defaults included) is mirrored into a
// resolved YAML tree, which becomes the run's provenance.
#pragma once

#include <yaml-cpp/yaml.h>

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "config/resolved_tree.hpp"
#include "core/config_error.hpp"
#include "core/params.hpp"
#include "core/pose.hpp"

namespace formsim {

/// Where values come from: the file, and which dotted keys were replaced by --set.
struct YamlSource {
  std::string file;
  std::set<std::string> overridden;
  /// The file's line of each overridden key the file itself gives (so errors can say what the
  /// --set replaced).
  std::map<std::string, int> overridden_lines;

  /// The --set key that `key` comes from (itself or a parent), "" when it comes from the file.
  std::string overrideOf(const std::string& key) const;
  /// The error for a value given by --set KEY: "--set: key 'a.b': message (replacing
  /// FILE:LINE)".
  ConfigError setError(const std::string& set_key, const std::string& key,
                       const std::string& message) const;

  /// The error for `key` at `node`: --set keys are reported as coming from "--set".
  ConfigError error(const std::string& key, const YAML::Node& node,
                    const std::string& message) const;
};

namespace yaml {
/// The 1-based line of a node in its file, 0 when unknown (the one lineOf for every YAML reader).
int lineOf(const YAML::Node& n);
/// Throws ConfigError naming both lines when a map anywhere below `node` repeats a key
/// (`key` is the dotted key of `node`, "" at the top); and naming the line when a value contains
/// itself through an alias, nests more than 64 levels or expands (aliases of aliases) to more
/// than 2 million values. Every YAML file is checked so before it is read.
void checkDuplicateKeys(const YAML::Node& node, const std::string& file, const std::string& key);
}  // namespace yaml

/// Why `path` cannot be read as an input file ("not found", "is a directory, not a file"), or
/// "" when it can be opened.
std::string inputFileProblem(const std::string& path);

/// Reads a YAML file whose top level must be a map; `what` names it in errors ("scenario").
/// Throws ConfigError with the file and, for syntax errors, the line; a directory, or a key
/// repeated in any map, is an error too.
YAML::Node loadYamlMap(const std::string& file, const std::string& what);

/// The same for YAML text a caller already has: `file` is the name its errors give (the file
/// the text came from, or one the caller names), and its lines are the text's.
YAML::Node parseYamlMap(const std::string& text, const std::string& file, const std::string& what);

/// A deep copy of `node` in which every node, keys included, keeps its position in the text it
/// was parsed from, so that errors read from a changed copy still name the original lines
/// (YAML::Clone gives every copied node an empty position).
YAML::Node copyWithMarks(const YAML::Node& node);

/// The closest candidate by edit distance, or "" when none is close.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

class MapReader {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  /// `node` must be a map (or null/absent, read as an empty map). What is read goes to `out`
  /// (a default one keeps nothing).
  MapReader(std::shared_ptr<const YamlSource> source, YAML::Node node, std::string key,
            ResolvedMap out = {});

  const std::string& key() const { return key_; }
  std::string keyOf(const std::string& name) const;
  bool has(const std::string& name) const;
  YAML::Node node() const { return node_; }
  const YamlSource& source() const { return *source_; }
  const std::shared_ptr<const YamlSource>& sourcePtr() const { return source_; }
  /// Error at this map (or at `name` inside it when present).
  ConfigError error(const std::string& name, const std::string& message) const;
  /// Error at the key `name` itself, at its line (the key is wrong, not its value).
  ConfigError keyError(const std::string& name, const std::string& message) const;

  double number(const std::string& name, double def, double min = -kInf, double max = kInf);
  double requiredNumber(const std::string& name, double min = -kInf, double max = kInf);
  long integer(const std::string& name, long def, long min, long max);
  bool boolean(const std::string& name, bool def);
  std::string text(const std::string& name, const std::string& def);
  std::string choice(const std::string& name, const std::string& def,
                     const std::vector<std::string>& choices);
  std::vector<double> numbers(const std::string& name, std::size_t size);  ///< required
  Vec2 vec2(const std::string& name, const Vec2& def);
  /// Required [x, y, theta] with |x|, |y| <= xy_bound (m) and |theta| <= angle_bound (rad).
  Pose2 pose(const std::string& name, double xy_bound, double angle_bound);
  /// A list of [x, y] points, at least `min_points`.
  std::vector<Vec2> points(const std::string& name, std::size_t min_points);

  /// A nested map (empty when absent).
  MapReader map(const std::string& name);
  /// The entries of a nested map in file order, each read by its own MapReader, in one pass
  /// (a lookup by name is linear in yaml-cpp, so reading N robots by name would be O(N^2)).
  std::vector<std::pair<std::string, MapReader>> entries(const std::string& name);
  /// The keys of a nested map in file order.
  std::vector<std::string> keysOf(const std::string& name) const;
  /// A nested sequence's nodes (empty when absent); marks it read.
  std::vector<YAML::Node> sequence(const std::string& name);
  /// Reads a ParamSet against declared specs; keys in `reserved` are left to the caller.
  ParamSet params(const std::vector<ParamSpec>& specs, const std::set<std::string>& reserved);
  /// Marks a key as read without reading it (the caller handles it).
  void consume(const std::string& name);

  /// Every key must have been read: reports the first unknown one.
  void finish(const std::vector<std::string>& extra_known = {}) const;

 private:
  YAML::Node child(const std::string& name) const;
  double toNumber(const std::string& name, const YAML::Node& n) const;
  void checkSpecRange(const ParamSpec& s, const YAML::Node& at, double v) const;
  ParamValue readValue(const ParamSpec& s);
  std::vector<double> readVector(const ParamSpec& s);
  std::vector<double> readPoints(const ParamSpec& s);
  void checkRange(const std::string& name, const YAML::Node& n, double v, double min,
                  double max) const;

  std::shared_ptr<const YamlSource> source_;
  YAML::Node node_;
  std::string key_;
  ResolvedMap out_;
  std::vector<std::string> known_;
  // The map's entries by key, built at the first lookup: yaml-cpp's own lookup converts every
  // key it passes to a string, which made reading a map quadratic in its size.
  mutable std::vector<std::pair<std::string, YAML::Node>> index_;
  mutable bool indexed_ = false;
};

}  // namespace formsim
