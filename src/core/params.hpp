// Typed parameters of a component (a controller, a plugin): each component declares its
// parameters once as ParamSpecs (name, type, unit, default, range, one-line description); the
// scenario loader validates a YAML map against them and hands the component a ParamSet that
// holds a value for every declared parameter. Components never see YAML.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/config_error.hpp"

namespace formsim {

enum class ParamType { kNumber, kInteger, kBool, kString, kVector };

struct ParamValue {
  ParamType type = ParamType::kNumber;
  double number = 0.0;      ///< kNumber and kInteger
  bool flag = false;        ///< kBool
  std::string text;         ///< kString
  std::vector<double> vec;  ///< kVector
  int line = 0;             ///< source line, 0 for a default
};

struct ParamSpec {
  std::string name;
  ParamValue def;           ///< default; its type is the parameter's type
  std::string unit;         ///< "m", "m/s", "rad", "" for dimensionless
  std::string description;  ///< one line
  double min = -std::numeric_limits<double>::infinity();  ///< inclusive bounds for numbers
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices;  ///< allowed strings, empty = any
  std::size_t vec_size = 0;          ///< required vector length, 0 = any

  static ParamSpec number(std::string name, double def, std::string unit, std::string desc,
                          double min = -std::numeric_limits<double>::infinity(),
                          double max = std::numeric_limits<double>::infinity());
  static ParamSpec integer(std::string name, long def, std::string desc, double min = 0,
                           double max = std::numeric_limits<double>::infinity());
  static ParamSpec boolean(std::string name, bool def, std::string desc);
  static ParamSpec choice(std::string name, std::string def, std::vector<std::string> choices,
                          std::string desc);
  static ParamSpec vector(std::string name, std::vector<double> def, std::size_t size,
                          std::string unit, std::string desc);
  /// Human-readable default, for `formsim list`.
  std::string defaultText() const;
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

/// Fills a ParamSet with the defaults of `specs` (for tests and programmatic use).
ParamSet defaultParams(const std::vector<ParamSpec>& specs);

}  // namespace formsim
