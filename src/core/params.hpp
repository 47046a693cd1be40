// Typed parameters of a component (a controller, a plugin, a scenario section), type-erased:
// ParamSpec describes one parameter (name, type, unit, default, range, one-line description)
// and ParamSet holds a value for every declared parameter. Components declare their parameters
// through a Schema<T> (core/schema.hpp), which produces the ParamSpecs from the struct's fields;
// the scenario loader validates a YAML map against them. Components never see YAML.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/config_error.hpp"

namespace formsim {

/// kPoints: a list of [x, y] points, stored flat (x0, y0, x1, y1, ...) in ParamValue::vec.
enum class ParamType { kNumber, kInteger, kBool, kString, kVector, kPoints };

struct ParamValue {
  ParamType type = ParamType::kNumber;
  double number = 0.0;      ///< kNumber and kInteger
  bool flag = false;        ///< kBool
  std::string text;         ///< kString
  std::vector<double> vec;  ///< kVector, kPoints (flat x, y pairs)
  int line = 0;             ///< source line, 0 for a default
};

struct ParamSpec {
  std::string name;
  ParamValue def;           ///< default; its type is the parameter's type
  std::string unit;         ///< "m", "m/s", "rad", "" for dimensionless
  std::string description;  ///< one line
  /// Bounds of a number, and of every element of a vector or point list. Always finite: a
  /// value that is huge or not finite is an input error, never a default.
  double min = 0.0;
  double max = 0.0;
  bool min_exclusive = false;
  bool max_exclusive = false;
  bool required = false;             ///< no default: the key must be given
  std::vector<std::string> choices;  ///< allowed strings, empty = any
  std::size_t vec_size = 0;          ///< vector length (0 = any); kPoints: the minimum count

  static ParamSpec number(std::string name, double def, std::string unit, std::string desc,
                          double min, double max);
  static ParamSpec integer(std::string name, long def, std::string desc, double min, double max);
  static ParamSpec boolean(std::string name, bool def, std::string desc);
  static ParamSpec choice(std::string name, std::string def, std::vector<std::string> choices,
                          std::string desc);
  static ParamSpec vector(std::string name, std::vector<double> def, std::size_t size,
                          std::string unit, std::string desc);
  /// Human-readable default, for `formsim list`.
  std::string defaultText() const;
  /// The allowed values: "[0, 0.8]", "(0, 10]", "off | on", "" for booleans.
  std::string rangeText() const;
  /// True when `v` lies in the range (end points as min_exclusive / max_exclusive say).
  bool inRange(double v) const;
};

/// Values for every declared parameter. Getters throw std::logic_error on an undeclared name
/// (a programming error), never on user input: that was validated before.
class ParamSet {
 public:
  ParamSet() = default;
  ParamSet(std::string source_file, std::string key_prefix)
      : file_(std::move(source_file)), prefix_(std::move(key_prefix)) {}

  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }
  bool has(const std::string& name) const { return values_.count(name) > 0; }

  double number(const std::string& name) const { return get(name).number; }
  long integer(const std::string& name) const { return static_cast<long>(get(name).number); }
  bool flag(const std::string& name) const { return get(name).flag; }
  const std::string& text(const std::string& name) const { return get(name).text; }
  const std::vector<double>& vec(const std::string& name) const { return get(name).vec; }
  const ParamValue& value(const std::string& name) const { return get(name); }

  /// The error a component raises for a bad combination of values (e.g. beta >= h + 1):
  /// it names the file, the line of `name` and its full dotted key.
  ConfigError error(const std::string& name, const std::string& message) const;

  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  const ParamValue& get(const std::string& name) const;

  std::string file_;
  std::string prefix_;
  std::map<std::string, ParamValue> values_;
};

/// The shortest readable text of a number in messages ("0.8", "1e+06").
std::string formatNumber(double v);

/// Fills a ParamSet with the defaults of `specs` (for tests and programmatic use).
ParamSet defaultParams(const std::vector<ParamSpec>& specs);

}  // namespace formsim
