#include "batch/experiment.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>

#include "config/yaml_reader.hpp"
#include "config/yaml_writer.hpp"
#include "core/hash.hpp"
#include "scenario/loader.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

using yaml::lineOf;

// The documented maximum of `seeds: N` and --seeds N.
constexpr std::uint64_t kMaxSeedCount = 10'000'000;
// Every run has a row in the output, and `formsim info` tabulates every combination: bounds
// that keep both within a machine's memory. (A sweep loads a combination when its run starts.)
constexpr std::uint64_t kMaxCombinations = 100'000;
constexpr std::uint64_t kMaxRuns = 1'000'000'000;

// Refuses an expansion beyond the bounds above, at the line of the axis or of seeds that
// crosses them, before anything is expanded further.
void checkExpansionSize(const Experiment& x, int seeds_line) {
  std::uint64_t combinations = 1;
  const auto check = [&](const SweepAxis& a, std::uint64_t n, const std::string& group) {
    combinations = combinations > kMaxCombinations ? combinations : combinations * n;
    if (combinations > kMaxCombinations)
      throw ConfigError(x.file, a.line, "sweep." + group + "." + a.key,
                        "the sweep has more than 10^5 parameter combinations; split it into "
                        "several experiments");
  };
  for (const SweepAxis& a : x.grid) check(a, a.values.size(), "grid");
  if (!x.zip.empty()) check(x.zip.front(), x.zip.front().values.size(), "zip");
  if (combinations * x.seeds.size() > kMaxRuns)
    throw ConfigError(x.file, seeds_line, "seeds",
                      std::to_string(combinations) + " combinations x " +
                          std::to_string(x.seeds.size()) +
                          " seeds is more than 10^9 runs; split the experiment or use --shard");
}

// A number as written, exactly: value = mantissa * 10^exponent, trailing zeros moved into the
// exponent (0.40 -> 4e-1). Ranges are expanded in these, so that 0.40 - 0.05 is 0.35 and not the
// double 0.35000000000000003 that binary floating point gives.
struct Decimal {
  std::int64_t mantissa = 0;
  int exponent = 0;
  bool operator==(const Decimal&) const = default;
};

// 18 digits hold every double's distinct decimal (17 significant digits) with one to spare and
// leave int64 room for the sums below.
constexpr std::int64_t kMaxMantissa = 1'000'000'000'000'000'000;

// Reads [+-]digits[.digits][(e|E)[+-]digits] with at most 18 significant digits; nullopt for
// any other spelling (hex, .inf, 20 digits), which the caller replaces by the double's shortest
// text.
std::optional<Decimal> parseDecimal(const std::string& text) {
  std::size_t i = 0;
  const auto digit = [&] { return i < text.size() && text[i] >= '0' && text[i] <= '9'; };
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  std::int64_t m = 0;
  int exponent = 0, significant = 0;
  bool any = false, dot = false;
  for (; i < text.size(); ++i) {
    if (text[i] == '.' && !dot) {
      dot = true;
      continue;
    }
    if (!digit()) break;
    any = true;
    if (dot) --exponent;
    if (m == 0 && text[i] == '0') continue;  // a leading zero
    if (++significant > 18) return std::nullopt;
    m = m * 10 + (text[i] - '0');
  }
  if (!any) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool below = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) below = text[i++] == '-';
    if (!digit()) return std::nullopt;
    int e = 0;
    for (; digit(); ++i) {
      if (e > 99999) return std::nullopt;
      e = e * 10 + (text[i] - '0');
    }
    exponent += below ? -e : e;
  }
  if (i != text.size()) return std::nullopt;
  while (m != 0 && m % 10 == 0) {
    m /= 10;
    ++exponent;
  }
  if (m == 0) exponent = 0;
  return Decimal{negative ? -m : m, exponent};
}

// The double nearest to m * 10^e (from_chars rounds correctly); NaN when out of range.
double nearestDouble(std::int64_t m, int e) {
  const std::string text = std::to_string(m) + "e" + std::to_string(e);
  double v = NAN;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  return r.ec == std::errc() && std::isfinite(v) ? v : NAN;
}
double nearestDouble(const Decimal& d) { return nearestDouble(d.mantissa, d.exponent); }

// m * 10^(d.exponent - e) for e <= d.exponent, or nullopt beyond 18 digits.
std::optional<std::int64_t> scaledTo(const Decimal& d, int e) {
  std::int64_t m = d.mantissa;
  for (int k = e; k < d.exponent && m != 0; ++k) {
    if (m >= kMaxMantissa / 10 || m <= -kMaxMantissa / 10) return std::nullopt;
    m *= 10;
  }
  return m;
}

// The text of a range bound to expand in decimal: the YAML scalar as written when it is a plain
// decimal that reads as `value`, else the shortest text of `value` (the same number).
std::string decimalSpelling(const YAML::Node& n, double value) {
  const std::string text = n.IsScalar() ? n.Scalar() : "";
  const std::optional<Decimal> d = parseDecimal(text);
  return d && nearestDouble(*d) == value ? text : exactText(value);
}

// The YAML text of a value: scalars as written, lists and maps in flow style.
std::string yamlText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

SweepValue valueOf(const YAML::Node& n) {
  // A quoted scalar (tag "!") is a string even when it looks like a number.
  if (n.IsScalar() && n.Tag() != "!") return SweepValue::fromText(n.Scalar());
  SweepValue v;
  v.text = yamlText(n);
  return v;
}

// A sweep axis: a list of values or an inclusive range {start, stop, step}.
SweepAxis readAxis(const std::shared_ptr<const YamlSource>& source, const std::string& parent,
                   const std::string& key, const YAML::Node& node) {
  SweepAxis axis;
  axis.key = key;
  axis.line = lineOf(node);
  const std::string where = parent + "." + key;
  if (node.IsSequence()) {
    if (node.size() == 0) throw source->error(where, node, "a swept key needs at least one value");
    for (const YAML::Node& item : node) axis.values.push_back(valueOf(item));
  } else if (node.IsMap()) {
    MapReader r(source, node, where);
    const double start = r.requiredNumber("start");
    const double stop = r.requiredNumber("stop");
    const double step = r.requiredNumber("step");
    r.finish();
    try {
      // Expanded from the text, not the doubles: 0.40 by -0.05 must give 0.35, the number meant.
      const std::vector<double> values =
          rangeValues(decimalSpelling(node["start"], start), decimalSpelling(node["stop"], stop),
                      decimalSpelling(node["step"], step));
      for (double v : values) axis.values.push_back(SweepValue::fromNumber(v));
    } catch (const std::invalid_argument& e) {
      throw r.error("step", e.what());
    }
  } else {
    throw source->error(where, node, "expected a list of values or {start, stop, step}");
  }
  return axis;
}

std::vector<SweepAxis> readAxes(const std::shared_ptr<const YamlSource>& source, MapReader& sweep,
                                const std::string& name, std::set<std::string>& seen) {
  std::vector<SweepAxis> axes;
  const YAML::Node parent = sweep.node();
  const YAML::Node n = parent.IsDefined() && parent.IsMap() ? parent[name] : YAML::Node();
  sweep.consume(name);
  if (!n.IsDefined() || n.IsNull()) return axes;
  if (!n.IsMap()) throw source->error(sweep.keyOf(name), n, "expected a map of dotted.key: values");
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second)
      throw source->error(sweep.keyOf(name) + "." + key, kv.second,
                          "key is already swept or set elsewhere in the experiment");
    axes.push_back(readAxis(source, sweep.keyOf(name), key, kv.second));
  }
  return axes;
}

Seeds readSeeds(const std::shared_ptr<const YamlSource>& source, const YAML::Node& n) {
  const auto integerOf = [&](const YAML::Node& s, double min) {
    double v = 0.0;
    try {
      v = s.IsScalar() ? s.as<double>() : NAN;
    } catch (const YAML::Exception&) {
      v = NAN;
    }
    if (!(v >= min && v <= 9007199254740991.0 && v == std::floor(v)))
      throw source->error("seeds", s,
                          min > 0 ? "expected a count >= 1 or a list of seeds"
                                  : "expected a non-negative integer seed");
    return static_cast<std::uint64_t>(v);
  };
  Seeds seeds;
  if (!n.IsDefined() || n.IsNull()) return seeds;
  if (n.IsSequence()) {
    if (n.size() == 0) throw source->error("seeds", n, "the list of seeds is empty");
    std::set<std::uint64_t> seen;
    for (const YAML::Node& s : n) {
      const std::uint64_t v = integerOf(s, 0.0);
      if (!seen.insert(v).second)
        throw source->error("seeds", s, "seed " + std::to_string(v) + " is listed twice");
      seeds.list.push_back(v);
    }
    return seeds;
  }
  seeds.count = integerOf(n, 1.0);
  if (seeds.count > kMaxSeedCount) throw source->error("seeds", n, "more than 10^7 seeds");
  return seeds;
}

BreakCriteria readBreak(const std::shared_ptr<const YamlSource>& source, MapReader b) {
  BreakCriteria c;
  c.timeout = b.number("timeout", 0.0, 0.0, 1e9);
  c.never_finished = b.boolean("never_finished", false);
  c.collision = b.boolean("collision", false);
  c.never_localized = b.boolean("never_localized", false);
  for (const YAML::Node& m : b.sequence("metrics")) {
    MapReader r(source, m, b.keyOf("metrics"));
    MetricBound bound;
    bound.line = lineOf(m);
    const std::string name = r.text("metric", "");
    const std::size_t slash = name.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == name.size())
      throw r.error("metric", "expected robot/metric, e.g. follower/min_separation");
    bound.robot = name.substr(0, slash);
    bound.metric = name.substr(slash + 1);
    if (r.has("below")) bound.below = r.number("below", 0.0);
    if (r.has("above")) bound.above = r.number("above", 0.0);
    bound.cause = *parseBreakCause(
        r.choice("cause", "metric_bound", {"collision", "lost_formation", "metric_bound"}));
    r.finish({"below", "above"});
    if (!bound.below && !bound.above) throw r.error("metric", "a bound needs below: or above:");
    c.bounds.push_back(bound);
  }
  b.finish();
  return c;
}

YAML::Node valueNode(const SweepValue& v) { return YAML::Load(v.text); }

YAML::Node flowList(const std::vector<SweepValue>& values) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (const SweepValue& v : values) seq.push_back(valueNode(v));
  seq.SetStyle(YAML::EmitterStyle::Flow);
  return seq;
}

// The canonical experiment: what was read, ranges expanded, defaults filled, in a fixed key
// order. Its text (with the base scenario's) is what the experiment hash covers.
std::string canonicalYaml(const Experiment& x, const std::string& description) {
  YAML::Node root(YAML::NodeType::Map);
  root["name"] = x.name;
  if (!description.empty()) root["description"] = description;
  root["base"] = x.base;
  YAML::Node set(YAML::NodeType::Map);
  for (const std::string& s : x.set) {
    const std::size_t eq = s.find('=');
    set[s.substr(0, eq)] = YAML::Load(s.substr(eq + 1));
  }
  root["set"] = set;
  YAML::Node sweep(YAML::NodeType::Map);
  YAML::Node grid(YAML::NodeType::Map), zip(YAML::NodeType::Map);
  for (const SweepAxis& a : x.grid) grid[a.key] = flowList(a.values);
  for (const SweepAxis& a : x.zip) zip[a.key] = flowList(a.values);
  sweep["grid"] = grid;
  sweep["zip"] = zip;
  root["sweep"] = sweep;
  // A count stays a count: 10^7 seeds as YAML nodes took gigabytes before the first run.
  if (x.seeds.list.empty()) {
    root["seeds"] = x.seeds.count;
  } else {
    YAML::Node seeds(YAML::NodeType::Sequence);
    for (std::uint64_t s : x.seeds.list) seeds.push_back(s);
    seeds.SetStyle(YAML::EmitterStyle::Flow);
    root["seeds"] = seeds;
  }
  YAML::Node br(YAML::NodeType::Map);
  br["timeout"] = x.criteria.timeout;
  br["never_finished"] = x.criteria.never_finished;
  br["collision"] = x.criteria.collision;
  // Only when set, so that experiments without it resolve (and hash) as they did before it.
  if (x.criteria.never_localized) br["never_localized"] = true;
  YAML::Node bounds(YAML::NodeType::Sequence);
  for (const MetricBound& b : x.criteria.bounds) {
    YAML::Node m(YAML::NodeType::Map);
    m["metric"] = b.name();
    if (b.below) m["below"] = YAML::Load(exactText(*b.below));
    if (b.above) m["above"] = YAML::Load(exactText(*b.above));
    // Only when named, so experiments written before causes existed keep their hash.
    if (b.cause != BreakCause::metric_bound) m["cause"] = std::string(toString(b.cause));
    m.SetStyle(YAML::EmitterStyle::Flow);
    bounds.push_back(m);
  }
  br["metrics"] = bounds;
  root["break"] = br;
  return writeYaml(root);
}

// Where each set or swept key is written, so that the loader's "--set" errors point there.
struct KeyLines {
  std::vector<std::pair<std::string, int>> lines;  // line 0: given on the command line
  std::string file;

  [[noreturn]] void rethrow(const ConfigError& e, const std::string& context) const {
    if (e.file() == "--set") {
      for (const auto& [key, line] : lines) {
        const std::string& k = e.key();
        const bool related = k == key || k.rfind(key + ".", 0) == 0 || key.rfind(k + ".", 0) == 0;
        if (!related) continue;
        if (line == 0) throw ConfigError("--set", 0, k, e.message() + context);
        throw ConfigError(file, line, k, e.message() + context);
      }
    }
    throw ConfigError(e.file(), e.line(), e.key(), e.message() + context);
  }
};

KeyLines keyLinesOf(const Experiment& x, const std::vector<int>& set_lines) {
  KeyLines k;
  k.file = x.file;
  for (std::size_t i = 0; i < x.set.size(); ++i)
    k.lines.push_back({x.set[i].substr(0, x.set[i].find('=')), set_lines[i]});
  for (const SweepAxis& a : x.grid) k.lines.push_back({a.key, a.line});
  for (const SweepAxis& a : x.zip) k.lines.push_back({a.key, a.line});
  return k;
}

// set: fixed overrides, dotted keys as in --set. Returns the line of each.
std::vector<int> readSet(const std::shared_ptr<const YamlSource>& source, const YAML::Node& root,
                         MapReader& top, std::set<std::string>& seen, Experiment& x) {
  std::vector<int> set_lines;
  const YAML::Node set = root["set"];
  top.consume("set");
  if (!set.IsDefined() || set.IsNull()) return set_lines;
  if (!set.IsMap()) throw source->error("set", set, "expected a map of dotted.key: value");
  for (const auto& kv : set) {
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) throw source->error("set." + key, kv.second, "key is set twice");
    x.set.push_back(key + "=" + yamlText(kv.second));
    set_lines.push_back(lineOf(kv.second));
  }
  return set_lines;
}

// sweep: grid axes and zip lists, the zip lists of equal length.
void readSweep(const std::shared_ptr<const YamlSource>& source, MapReader& top,
               std::set<std::string>& seen, Experiment& x) {
  MapReader sweep = top.map("sweep");
  x.grid = readAxes(source, sweep, "grid", seen);
  x.zip = readAxes(source, sweep, "zip", seen);
  sweep.finish();
  for (const SweepAxis& a : x.zip)
    if (a.values.size() != x.zip.front().values.size())
      throw ConfigError(x.file, a.line, "sweep.zip." + a.key,
                        "zip lists must have equal lengths: " + std::to_string(a.values.size()) +
                            " values here, " + std::to_string(x.zip.front().values.size()) +
                            " for '" + x.zip.front().key + "'");
}

// Command-line changes: --seeds N and --set after the file's set: (line 0: the command line).
void applyCommandLine(const ExperimentOptions& options, Experiment& x,
                      std::vector<int>& set_lines) {
  if (options.seeds) {
    if (*options.seeds < 1 || *options.seeds > kMaxSeedCount)
      throw ConfigError("--seeds", 0, "", "must be from 1 to 10^7");
    x.seeds = Seeds{*options.seeds, {}};
  }
  for (const std::string& s : options.sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--set", 0, s, "expected dotted.key=value");
    const std::string key = s.substr(0, eq);
    for (const std::string& k : x.sweptKeys())
      if (k == key) throw ConfigError("--set", 0, key, "key is swept by the experiment");
    // A later --set of a key in set: replaces it.
    bool replaced = false;
    for (std::size_t i = 0; i < x.set.size(); ++i)
      if (x.set[i].substr(0, x.set[i].find('=')) == key) {
        x.set[i] = s;
        set_lines[i] = 0;
        replaced = true;
      }
    if (!replaced) {
      x.set.push_back(s);
      set_lines.push_back(0);
    }
  }
}

// The base scenario with set: applied; errors point at the set: line. Every break bound must
// name one of its robots.
ScenarioSpec loadBase(Experiment& x, const std::vector<int>& set_lines,
                      ControllerRegistry& registry) {
  const KeyLines lines = keyLinesOf(x, set_lines);
  ScenarioSpec base;
  try {
    x.base_scenario = parseScenarioFile(x.base_file);
    LoadOptions lo;
    lo.overrides = x.set;
    lo.strict = x.strict;
    base = loadScenario(x.base_scenario, lo, registry);
  } catch (const ConfigError& e) {
    lines.rethrow(e, "");
  }
  for (const MetricBound& b : x.criteria.bounds)
    if (base.robotIndex(b.robot) < 0) {
      std::vector<std::string> names;
      for (const RobotSpec& r : base.robots) names.push_back(r.name);
      const std::string hint = didYouMean(b.robot, names);
      throw ConfigError(x.file, b.line, "break.metrics",
                        "no robot '" + b.robot + "' in the base scenario" +
                            (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
  return base;
}

}  // namespace

std::vector<double> rangeValues(const std::string& start_text, const std::string& stop_text,
                                const std::string& step_text) {
  const auto read = [](const std::string& text) {
    const std::optional<Decimal> d = parseDecimal(text);
    if (!d || std::isnan(nearestDouble(*d)))
      throw std::invalid_argument("'" + text + "' is not a finite decimal number");
    return *d;
  };
  const Decimal start = read(start_text), stop = read(stop_text), step = read(step_text);
  if (step.mantissa == 0) throw std::invalid_argument("step must not be 0");
  // The count in doubles first, so that a huge range is rejected before the exact arithmetic
  // below could overflow.
  const double q = (nearestDouble(stop) - nearestDouble(start)) / nearestDouble(step);
  if (q < -1e-9)
    throw std::invalid_argument("step " + step_text + " points away from stop " + stop_text);
  if (q > 1e7 + 1) throw std::invalid_argument("range has more than 10^7 values");
  if (start == stop) return {nearestDouble(start)};

  // Integers in units of the finest decimal place of the three: 0.40, 0.10, -0.05 -> 40, 10, -5.
  int e = step.exponent;
  for (const Decimal* d : {&start, &stop})
    if (d->mantissa != 0) e = std::min(e, d->exponent);
  const std::optional<std::int64_t> s = scaledTo(start, e), p = scaledTo(stop, e),
                                    t = scaledTo(step, e);
  if (!s || !p || !t)
    throw std::invalid_argument("start " + start_text + ", stop " + stop_text + " and step " +
                                step_text +
                                " need more than 18 significant digits at the step's precision "
                                "(the values would not be distinct doubles); list the values");
  // Distance and step made positive: d = n steps of size a, up to a remainder within 1e-9 of a
  // step (the tolerance lets a rounded step such as 0.333333333333 reach stop 1).
  const std::int64_t sign = *t < 0 ? -1 : 1;
  const std::int64_t a = sign * *t, d = sign * (*p - *s);
  if (d < 0 && static_cast<double>(-d) > 1e-9 * static_cast<double>(a))
    throw std::invalid_argument("step " + step_text + " points away from stop " + stop_text);
  const std::int64_t n = d <= 0 ? 0 : (2 * d + a) / (2 * a);  // round(d / a), halves up
  const std::int64_t rest = d - n * a;
  if (std::fabs(static_cast<double>(rest)) > 1e-9 * static_cast<double>(a))
    throw std::invalid_argument("step " + step_text + " does not land on stop " + stop_text +
                                " from start " + start_text);
  if (n > 10'000'000) throw std::invalid_argument("range has more than 10^7 values");
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(n) + 1);
  for (std::int64_t i = 0; i < n; ++i) v.push_back(nearestDouble(*s + i * *t, e));
  // The last value is stop as written, also when a rounded step reached it only within 1e-9.
  v.push_back(n == 0 ? nearestDouble(start) : nearestDouble(stop));
  return v;
}

std::vector<double> rangeValues(double start, double stop, double step) {
  return rangeValues(exactText(start), exactText(stop), exactText(step));
}

bool Seeds::operator==(const std::vector<std::uint64_t>& seeds) const {
  if (seeds.size() != size()) return false;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (seeds[i] != (*this)[i]) return false;
  return true;
}

std::string Experiment::hashHex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

std::size_t Experiment::combinationCount() const {
  std::size_t n = 1;
  for (const SweepAxis& a : grid) n *= a.values.size();
  if (!zip.empty()) n *= zip.front().values.size();
  return n;
}

std::vector<std::string> Experiment::sweptKeys() const {
  std::vector<std::string> keys;
  for (const SweepAxis& a : grid) keys.push_back(a.key);
  for (const SweepAxis& a : zip) keys.push_back(a.key);
  return keys;
}

std::vector<bool> Experiment::numericKeys() const {
  std::vector<bool> numeric;
  const auto all = [](const SweepAxis& a) {
    for (const SweepValue& v : a.values)
      if (!v.numeric) return false;
    return true;
  };
  for (const SweepAxis& a : grid) numeric.push_back(all(a));
  for (const SweepAxis& a : zip) numeric.push_back(all(a));
  return numeric;
}

RunPoint Experiment::point(std::size_t index) const {
  // Seeds are innermost: consecutive runs share a combination.
  RunPoint p;
  p.index = index;
  p.combination = index / seeds.size();
  p.seed = seeds[index % seeds.size()];
  return p;
}

std::vector<SweepValue> Experiment::values(std::size_t combination) const {
  // combination = ((g0 * |g1| + g1) * ... * |zip|) + z: the zip group varies fastest, then the
  // last grid axis.
  std::vector<SweepValue> out(grid.size() + zip.size());
  std::size_t rest = combination;
  if (!zip.empty()) {
    const std::size_t z = rest % zip.front().values.size();
    rest /= zip.front().values.size();
    for (std::size_t a = 0; a < zip.size(); ++a) out[grid.size() + a] = zip[a].values[z];
  }
  for (std::size_t a = grid.size(); a-- > 0;) {
    out[a] = grid[a].values[rest % grid[a].values.size()];
    rest /= grid[a].values.size();
  }
  return out;
}

std::vector<std::string> Experiment::overrides(std::size_t combination) const {
  std::vector<std::string> o = set;
  const std::vector<std::string> keys = sweptKeys();
  const std::vector<SweepValue> v = values(combination);
  for (std::size_t i = 0; i < keys.size(); ++i) o.push_back(keys[i] + "=" + v[i].text);
  return o;
}

Experiment loadExperiment(const std::string& file, const ExperimentOptions& options,
                          ControllerRegistry& registry) {
  auto source = std::make_shared<YamlSource>();
  source->file = file;
  YAML::Node root = loadYamlMap(file, "experiment");

  Experiment x;
  x.file = file;
  x.strict = options.strict;
  MapReader top(source, root, "");
  x.name = top.text("name", fs::path(file).stem().string());
  const std::string description = top.text("description", "");
  x.base = top.text("base", "");
  if (x.base.empty()) throw top.error("base", "missing required base scenario path");
  x.base_file = fs::path(x.base).is_absolute()
                    ? x.base
                    : (fs::path(file).parent_path() / x.base).lexically_normal().string();
  if (const std::string problem = inputFileProblem(x.base_file); !problem.empty())
    throw top.error("base",
                    std::string("base scenario ").append(x.base_file).append(" ").append(problem));

  std::set<std::string> seen;  // set and swept keys: each once
  std::vector<int> set_lines = readSet(source, root, top, seen, x);
  readSweep(source, top, seen, x);
  x.seeds = readSeeds(source, static_cast<const YAML::Node&>(root)["seeds"]);
  top.consume("seeds");
  x.criteria = readBreak(source, top.map("break"));
  top.finish();
  applyCommandLine(options, x, set_lines);
  const YAML::Node seeds_node = static_cast<const YAML::Node&>(root)["seeds"];
  checkExpansionSize(x, seeds_node ? lineOf(seeds_node) : 0);

  // The base scenario with set: applied must load; its resolved text is part of the hash.
  const ScenarioSpec base = loadBase(x, set_lines, registry);
  x.base_yaml = base.resolved_yaml;
  x.plugins = base.plugins;
  // Once per experiment, not once per combination.
  for (const std::string& w : base.warnings) std::cerr << "formsim: " << w << "\n";
  x.resolved_yaml = canonicalYaml(x, description);
  x.hash = fnv1a(x.base_yaml, fnv1a(x.resolved_yaml + "\n---\n"));
  return x;
}

ScenarioSpec loadCombination(const Experiment& x, std::size_t combination,
                             ControllerRegistry& registry) {
  // The set: lines were only needed for errors in loadExperiment; here every set: key was
  // already validated, so a failure comes from a swept value.
  std::vector<int> set_lines(x.set.size(), 0);
  KeyLines lines = keyLinesOf(x, set_lines);
  lines.lines.erase(lines.lines.begin(),
                    lines.lines.begin() + static_cast<std::ptrdiff_t>(x.set.size()));
  LoadOptions lo;
  lo.overrides = x.overrides(combination);
  lo.strict = x.strict;
  try {
    return loadScenario(x.base_scenario, lo, registry);
  } catch (const ConfigError& e) {
    const std::vector<std::string> keys = x.sweptKeys();
    std::string context = " (in the combination";
    const std::vector<SweepValue> v = x.values(combination);
    for (std::size_t i = 0; i < keys.size(); ++i) context += " " + keys[i] + "=" + v[i].text;
    lines.rethrow(e, context + ")");
  }
}

std::vector<std::size_t> valueCombinations(const Experiment& x) {
  // combination = ((g0 * |g1| + g1) * ... ) * |zip| + z, as Experiment::values reads it.
  std::vector<std::size_t> sizes;
  for (const SweepAxis& a : x.grid) sizes.push_back(a.values.size());
  if (!x.zip.empty()) sizes.push_back(x.zip.front().values.size());
  std::vector<std::size_t> combinations = {0};
  std::size_t stride = 1;
  for (std::size_t a = sizes.size(); a-- > 0;) {
    for (std::size_t v = 1; v < sizes[a]; ++v) combinations.push_back(v * stride);
    stride *= sizes[a];
  }
  std::sort(combinations.begin(), combinations.end());
  return combinations;
}

void checkSweptValues(const Experiment& x, ControllerRegistry& registry) {
  for (std::size_t c : valueCombinations(x)) (void)loadCombination(x, c, registry);
}

std::vector<ScenarioSpec> loadCombinations(const Experiment& x, ControllerRegistry& registry) {
  std::vector<ScenarioSpec> specs;
  specs.reserve(x.combinationCount());
  for (std::size_t c = 0; c < x.combinationCount(); ++c)
    specs.push_back(loadCombination(x, c, registry));
  return specs;
}

}  // namespace formsim
