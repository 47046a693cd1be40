#include "core/params.hpp"

#include <sstream>
#include <stdexcept>

namespace formsim {

ParamSpec ParamSpec::number(std::string name, double def, std::string unit, std::string desc,
                            double min, double max) {
  ParamSpec s;
  s.name = std::move(name);
  s.def.type = ParamType::kNumber;
  s.def.number = def;
  s.unit = std::move(unit);
  s.description = std::move(desc);
  s.min = min;
  s.max = max;
  return s;
}

ParamSpec ParamSpec::integer(std::string name, long def, std::string desc, double min, double max) {
  ParamSpec s;
  s.name = std::move(name);
  s.def.type = ParamType::kInteger;
  s.def.number = static_cast<double>(def);
  s.description = std::move(desc);
  s.min = min;
  s.max = max;
  return s;
}

ParamSpec ParamSpec::boolean(std::string name, bool def, std::string desc) {
  ParamSpec s;
  s.name = std::move(name);
  s.def.type = ParamType::kBool;
  s.def.flag = def;
  s.description = std::move(desc);
  return s;
}

ParamSpec ParamSpec::choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string desc) {
  ParamSpec s;
  s.name = std::move(name);
  s.def.type = ParamType::kString;
  s.def.text = std::move(def);
  s.choices = std::move(choices);
  s.description = std::move(desc);
  return s;
}

ParamSpec ParamSpec::vector(std::string name, std::vector<double> def, std::size_t size,
                            std::string unit, std::string desc) {
  ParamSpec s;
  s.name = std::move(name);
  s.def.type = ParamType::kVector;
  s.def.vec = std::move(def);
  s.vec_size = size;
  s.unit = std::move(unit);
  s.description = std::move(desc);
  return s;
}

std::string ParamSpec::defaultText() const {
  if (required) return "required";
  std::ostringstream os;
  switch (def.type) {
    case ParamType::kNumber:
    case ParamType::kInteger:
      os << def.number;
      break;
    case ParamType::kBool:
      os << (def.flag ? "true" : "false");
      break;
    case ParamType::kString:
      os << def.text;
      break;
    case ParamType::kVector:
      os << '[';
      for (std::size_t i = 0; i < def.vec.size(); ++i) os << (i ? ", " : "") << def.vec[i];
      os << ']';
      break;
    case ParamType::kPoints:
      os << '[';
      for (std::size_t i = 0; i + 1 < def.vec.size(); i += 2)
        os << (i ? ", " : "") << '[' << def.vec[i] << ", " << def.vec[i + 1] << ']';
      os << ']';
      break;
  }
  return os.str();
}

std::string formatNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string ParamSpec::rangeText() const {
  switch (def.type) {
    case ParamType::kBool:
      return "true | false";
    case ParamType::kString: {
      std::string s;
      for (const std::string& c : choices) s += (s.empty() ? "" : " | ") + c;
      return s;
    }
    default: {
      std::ostringstream os;
      os << (min_exclusive ? '(' : '[') << min << ", " << max << (max_exclusive ? ')' : ']');
      return os.str();
    }
  }
}

bool ParamSpec::inRange(double v) const {
  const bool lo = min_exclusive ? v > min : v >= min;
  const bool hi = max_exclusive ? v < max : v <= max;
  return lo && hi;
}

const ParamValue& ParamSet::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("undeclared parameter '" + name + "'");
  return it->second;
}

ConfigError ParamSet::error(const std::string& name, const std::string& message) const {
  const auto it = values_.find(name);
  const int line = it == values_.end() ? 0 : it->second.line;
  return ConfigError(file_, line, prefix_.empty() ? name : prefix_ + "." + name, message);
}

ParamSet defaultParams(const std::vector<ParamSpec>& specs) {
  ParamSet p;
  for (const ParamSpec& s : specs) p.set(s.name, s.def);
  return p;
}

}  // namespace formsim
