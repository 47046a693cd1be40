#include "batch/regress.hpp"

#include <fnmatch.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "batch/worker_pool.hpp"
#include "config/yaml_reader.hpp"
#include "control/controller.hpp"
#include "core/config_error.hpp"
#include "core/random.hpp"
#include "io/atomic_write.hpp"
#include "io/csv.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

constexpr const char* kHeader = "key,metric,stat,baseline,tol,why";

std::string num(double v, int digits = 12) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string resolve(const std::string& base_dir, const std::string& rel) {
  const fs::path p(rel);
  return (p.is_absolute() ? p : fs::path(base_dir) / p).lexically_normal().string();
}

std::vector<std::string> readStrings(const YamlSource& source, MapReader& r,
                                     const std::string& name) {
  std::vector<std::string> out;
  for (const YAML::Node& n : r.sequence(name)) {
    if (!n.IsScalar()) throw source.error(r.keyOf(name), n, "expected a list of strings");
    out.push_back(n.as<std::string>());
  }
  return out;
}

EnsembleSettings readEnsemble(const std::shared_ptr<const YamlSource>& source, MapReader r,
                              const EnsembleSettings& def) {
  EnsembleSettings e = def;
  e.members =
      static_cast<std::size_t>(r.integer("members", static_cast<long>(def.members), 2, 100000));
  e.k = r.number("k", def.k, 0.5, 100.0);
  e.start_jitter = r.number("start_jitter", def.start_jitter, 0.0, 1.0);
  if (r.has("quantiles")) {
    e.quantiles.clear();
    for (const YAML::Node& n : r.sequence("quantiles")) {
      double q = -1.0;
      try {
        q = n.as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!(q > 0.0 && q < 1.0))
        throw source->error(r.keyOf("quantiles"), n, "each quantile must be in (0, 1)");
      e.quantiles.push_back(q);
    }
  }
  r.finish();
  return e;
}

std::vector<ToleranceRule> readRules(const std::shared_ptr<const YamlSource>& source,
                                     const std::vector<YAML::Node>& items, const std::string& key) {
  std::vector<ToleranceRule> rules;
  for (const YAML::Node& n : items) {
    MapReader r(source, n, key);
    ToleranceRule rule;
    rule.name = r.text("name", "");
    rule.case_glob = r.text("case", "*");
    rule.metric_glob = r.text("metric", "*");
    const std::string mode = r.choice("mode", "any", {"any", "deterministic", "ensemble"});
    if (mode != "any")
      rule.mode = mode == "ensemble" ? RegressMode::kEnsemble : RegressMode::kDeterministic;
    rule.relative = r.choice("kind", "abs", {"abs", "rel"}) == "rel";
    rule.tol = r.requiredNumber("tol", 0.0);
    rule.why = r.text("why", "");
    if (rule.name.empty()) throw r.error("name", "every rule needs a name");
    r.finish();
    rules.push_back(rule);
  }
  return rules;
}

const ToleranceRule* ruleFor(const RegressSuite& suite, const RegressCase& c,
                             const std::string& metric) {
  const std::string& id = c.id;
  for (const ToleranceRule& r : suite.rules)
    if ((!r.mode || *r.mode == c.mode) && fnmatch(r.case_glob.c_str(), id.c_str(), 0) == 0 &&
        fnmatch(r.metric_glob.c_str(), metric.c_str(), 0) == 0)
      return &r;
  return nullptr;
}

using MemberMetrics = std::pair<std::size_t, std::map<std::pair<std::string, std::string>, double>>;

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

bool withinTolerance(const BaselineRow& row, double now) {
  // Equal is within any tolerance: also +inf against +inf, whose difference is NaN.
  if (now == row.baseline) return true;
  if (std::isinf(row.baseline) || std::isinf(now)) return false;  // one never happened
  if (std::isnan(row.baseline) || std::isnan(now))
    return std::isnan(row.baseline) && std::isnan(now);
  // Baselines are stored to 12 significant digits; allow that rounding on top of the tolerance.
  return std::abs(now - row.baseline) <= row.tol + 1e-11 * std::abs(row.baseline);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Statistics

double quantileOf(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  if (sorted[hi] == sorted[lo]) return sorted[lo];  // also two infinite members: not inf - inf
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double quantileStandardError(const std::vector<double>& sorted, double q) {
  const auto n = static_cast<double>(sorted.size());
  if (sorted.size() < 2) return 0.0;
  // The rank of the sample quantile is Binomial(n, q): +-1 standard deviation of the rank is a
  // distribution-free ~68 % interval of the quantile, so its half-width estimates one SE.
  const double spread = std::sqrt(n * q * (1.0 - q));
  const double lo = std::clamp(q - spread / n, 0.0, 1.0);
  const double hi = std::clamp(q + spread / n, 0.0, 1.0);
  return 0.5 * (quantileOf(sorted, hi) - quantileOf(sorted, lo));
}

std::string quantileName(double q) {
  std::string name = "p";
  name += num(q * 100.0, 6);
  return name;
}

// ---------------------------------------------------------------------------------------------
// CASES.yaml

RegressSuite loadRegressSuite(const std::string& file) {
  auto source = std::make_shared<YamlSource>();
  source->file = file;
  YAML::Node root = loadYamlMap(file, "regression cases");
  MapReader top(source, root, "");
  const std::string dir = fs::path(file).parent_path().string();
  RegressSuite suite;
  suite.file = file;
  suite.baselines_dir = resolve(dir, top.text("baselines", "baselines"));

  if (top.has("tolerances")) {
    const YAML::Node t = top.node()["tolerances"];
    if (t.IsScalar()) {
      const std::string rules_file = resolve(dir, top.text("tolerances", ""));
      auto rsource = std::make_shared<YamlSource>();
      rsource->file = rules_file;
      MapReader rtop(rsource, loadYamlMap(rules_file, "tolerance rules"), "");
      suite.rules = readRules(rsource, rtop.sequence("rules"), "rules");
      rtop.finish();
    } else {
      suite.rules = readRules(source, top.sequence("tolerances"), "tolerances");
    }
  }
  if (suite.rules.empty())
    throw top.error("tolerances", "no tolerance rules: give a rules file or a list of rules");

  const EnsembleSettings ensemble_defaults = readEnsemble(source, top.map("ensemble"), {});
  const std::vector<YAML::Node> items = top.sequence("cases");
  if (items.empty()) throw top.error("cases", "no cases");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string key = "cases[" + std::to_string(i) + "]";
    MapReader r(source, items[i], key);
    RegressCase c;
    c.line = yaml::lineOf(items[i]);
    c.id = r.text("id", "");
    if (c.id.empty() || c.id.find_first_of("/\\ ,\"") != std::string::npos)
      throw r.error("id", "every case needs an id without '/', spaces, commas or quotes");
    for (const RegressCase& other : suite.cases)
      if (other.id == c.id) throw r.error("id", "duplicate case id '" + c.id + "'");
    c.scenario = r.text("scenario", "");
    if (c.scenario.empty()) throw r.error("scenario", "every case needs a scenario file");
    c.scenario_path = resolve(dir, c.scenario);
    if (!fs::exists(c.scenario_path)) throw r.error("scenario", "no such file: " + c.scenario_path);
    c.set = readStrings(*source, r, "set");
    for (const std::string& s : c.set)
      if (s.find('=') == std::string::npos) throw r.error("set", "'" + s + "' is not KEY=VALUE");
    if (r.has("seed"))
      c.seed =
          static_cast<std::uint64_t>(r.integer("seed", 1, 0, std::numeric_limits<long>::max()));
    const std::string mode = r.choice("mode", "", {"deterministic", "ensemble"});
    if (mode.empty()) throw r.error("mode", "every case needs mode: deterministic | ensemble");
    c.mode = mode == "ensemble" ? RegressMode::kEnsemble : RegressMode::kDeterministic;
    if (r.has("ensemble")) {
      if (c.mode != RegressMode::kEnsemble)
        throw r.error("ensemble", "only an ensemble case takes ensemble settings");
      c.ensemble = readEnsemble(source, r.map("ensemble"), ensemble_defaults);
    } else {
      c.ensemble = ensemble_defaults;
    }
    r.finish({"what"});
    suite.cases.push_back(std::move(c));
  }
  top.finish();
  return suite;
}

std::string caseSignature(const RegressCase& c) {
  std::ostringstream os;
  os << "scenario=" << c.scenario << " set=[";
  for (std::size_t i = 0; i < c.set.size(); ++i) os << (i ? "; " : "") << c.set[i];
  os << "] seed=" << (c.seed ? std::to_string(*c.seed) : std::string("scenario"));
  if (c.mode == RegressMode::kDeterministic) {
    os << " mode=deterministic";
  } else {
    os << " mode=ensemble members=" << c.ensemble.members << " k=" << num(c.ensemble.k)
       << " start_jitter=" << num(c.ensemble.start_jitter) << " quantiles=";
    for (std::size_t i = 0; i < c.ensemble.quantiles.size(); ++i)
      os << (i ? "," : "") << num(c.ensemble.quantiles[i]);
  }
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// Running

RegressSamples runRegressCase(const RegressCase& c, const std::vector<std::string>& extra_set,
                              std::size_t jobs) {
  ControllerRegistry registry = builtinControllers();
  LoadOptions base;
  base.overrides = c.set;
  base.overrides.insert(base.overrides.end(), extra_set.begin(), extra_set.end());
  if (c.seed) base.seed = *c.seed;
  const ScenarioSpec base_spec = loadScenario(c.scenario_path, base, registry);

  // Member i: seed first + i, every robot's start moved by a uniform draw in [-a, a] on x and y
  // (its own stream, so the run's streams are untouched). The chaotic cases' spread comes from
  // these 0.1 mm nudges when the scenario has no noise of its own. A member is the loaded spec
  // changed, not the scenario loaded again: the seed is only stored by the loader, and
  // withStarts moves what the loader derives from a start.
  std::vector<ScenarioSpec> specs;
  const std::size_t members = c.mode == RegressMode::kEnsemble ? c.ensemble.members : 1;
  for (std::size_t i = 0; i < members; ++i) {
    if (c.mode == RegressMode::kDeterministic) {
      specs.push_back(base_spec);
      break;
    }
    const std::uint64_t seed = base_spec.seed + i;
    const double a = c.ensemble.start_jitter;
    std::vector<Pose2> starts;
    for (const RobotSpec& rs : base_spec.robots) {
      Pose2 start = rs.start;
      if (a > 0.0) {
        RandomStream rng(streamSeed(seed, rs.name, "regress_start_jitter"));
        const double dx = rng.uniform(-a, a), dy = rng.uniform(-a, a);
        start.x += dx;
        start.y += dy;
      }
      starts.push_back(start);
    }
    specs.push_back(a > 0.0 ? withStarts(base_spec, starts) : base_spec);
    specs.back().seed = seed;
  }

  WorkerPool<MemberMetrics> pool(jobs, specs.size());
  pool.start([&](std::size_t k) {
    MemberMetrics m;
    m.first = k;
    const RunResult result = runScenario(specs[k], registry);
    for (const RobotResult& r : result.robots)
      for (const auto& [name, v] : r.metrics) m.second[{r.name, name}] = v;
    return m;
  });
  std::vector<MemberMetrics> got(specs.size());
  for (bool finished = false; !finished;)
    for (MemberMetrics& m : pool.collect(std::chrono::milliseconds(200), finished))
      got[m.first] = std::move(m);
  pool.join();

  // By member index, so the samples are the same whatever the thread count.
  RegressSamples samples;
  for (const MemberMetrics& m : got)
    for (const auto& [key, v] : m.second) samples[key].push_back(v);
  for (auto& [key, values] : samples)
    if (values.size() != specs.size())
      throw std::runtime_error("case " + c.id + ": metric " + key.first + "/" + key.second +
                               " is missing from some members");
  return samples;
}

// ---------------------------------------------------------------------------------------------
// Baselines and comparison

std::vector<BaselineRow> baselineRows(const RegressSuite& suite, const RegressCase& c,
                                      const RegressSamples& samples) {
  std::vector<BaselineRow> rows;
  for (const auto& [key, values] : samples) {
    const ToleranceRule* rule = ruleFor(suite, c, key.second);
    if (!rule)
      throw ConfigError(suite.file, 0, "tolerances",
                        "no rule matches case '" + c.id + "' metric '" + key.second + "'");
    auto floorOf = [&](double v) {
      return rule->relative ? rule->tol * (std::isnan(v) ? 0.0 : std::abs(v)) : rule->tol;
    };
    const std::string rule_text =
        std::string(rule->relative ? "rel " : "abs ") + num(rule->tol) + " (" + rule->name + ")";
    if (c.mode == RegressMode::kDeterministic) {
      rows.push_back(
          {key.first, key.second, "value", values[0], floorOf(values[0]), "rule " + rule_text});
      continue;
    }
    std::vector<double> finite;
    for (double v : values)
      if (!std::isnan(v)) finite.push_back(v);
    std::sort(finite.begin(), finite.end());
    const double n = static_cast<double>(finite.size());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double mean = nan, se = 0.0;
    if (!finite.empty()) {
      double sum = 0.0;
      for (double v : finite) sum += v;
      mean = sum / n;
      double ss = 0.0;
      for (double v : finite) ss += (v - mean) * (v - mean);
      se = finite.size() > 1 ? std::sqrt(ss / (n - 1.0)) / std::sqrt(n) : 0.0;
    }
    // Two ensembles of the same behaviour differ by N(0, 2 SE^2): k SE sqrt(2) allows k of their
    // standard deviations; never tighter than the deterministic rule.
    // `of` names the binding: clang 14 (the fuzz build) cannot capture a structured binding.
    auto add = [&, &of = key](const std::string& stat, double value, double stat_se,
                              const char* how) {
      const double from_se = c.ensemble.k * stat_se * std::sqrt(2.0);
      const double floor = floorOf(value);
      std::string why = std::string(how) + " " + num(stat_se, 3) + "; k " + num(c.ensemble.k);
      if (floor > from_se) why = "floor: rule " + rule_text + "; " + why;
      rows.push_back({of.first, of.second, stat, value, std::max(from_se, floor), why});
    };
    add("mean", mean, se, "SE");
    for (double q : c.ensemble.quantiles)
      add(quantileName(q), finite.empty() ? nan : quantileOf(finite, q),
          quantileStandardError(finite, q), "order-statistic SE");
    if (finite.size() != values.size())
      rows.push_back({key.first, key.second, "nan_count",
                      static_cast<double>(values.size() - finite.size()), 0.0,
                      "members whose value is NaN"});
  }
  return rows;
}

CaseOutcome compareWithBaseline(const std::string& id, const Baseline& baseline,
                                const std::vector<BaselineRow>& now) {
  CaseOutcome out;
  out.id = id;
  std::map<std::tuple<std::string, std::string, std::string>, double> fresh;
  for (const BaselineRow& r : now) fresh[{r.key, r.metric, r.stat}] = r.baseline;
  std::map<std::tuple<std::string, std::string, std::string>, bool> seen;
  for (const BaselineRow& row : baseline.rows) {
    ++out.compared;
    const auto key = std::make_tuple(row.key, row.metric, row.stat);
    seen[key] = true;
    const auto it = fresh.find(key);
    if (it == fresh.end()) {
      // A nan_count row missing now means no member is NaN any more: that is a count of 0.
      if (row.stat == "nan_count") {
        out.moved.push_back({row, 0.0});
        continue;
      }
      out.moved.push_back({row, std::nullopt});
    } else if (!withinTolerance(row, it->second)) {
      out.moved.push_back({row, it->second});
    }
  }
  for (const BaselineRow& r : now) {
    if (seen.count({r.key, r.metric, r.stat})) continue;
    if (r.stat == "nan_count") {
      BaselineRow zero = r;
      zero.baseline = 0.0;
      zero.tol = 0.0;
      out.moved.push_back({zero, r.baseline});
      continue;
    }
    out.notes.push_back("new " + r.key + "/" + r.metric + " " + r.stat + " = " + num(r.baseline) +
                        " (not in the baseline; --update adds it)");
  }
  return out;
}

std::string baselinePath(const RegressSuite& suite, const RegressCase& c) {
  return (fs::path(suite.baselines_dir) / (c.id + ".csv")).string();
}

Baseline readBaseline(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(path, 0, "",
                      "no baseline; write it with `formsim regress CASES.yaml --update`");
  Baseline b;
  CsvReader::Options options;
  options.comment = '#';
  options.skip_blank_lines = true;
  options.on_comment = [&b](const std::string& line, int) {
    if (line.rfind("# signature: ", 0) == 0) b.signature = line.substr(13);
  };
  CsvReader csv(in, path, options);
  const std::vector<std::string> header = parseCsvRecord(kHeader);
  std::vector<std::string> f;
  if (!csv.next(f)) throw ConfigError(path, 0, "", "no header line; rewrite it with --update");
  if (f != header)
    throw ConfigError(path, csv.line(), "", "header must be '" + std::string(kHeader) + "'");
  while (csv.next(f)) {
    const int lineno = csv.line();
    if (f.size() != header.size()) throw ConfigError(path, lineno, "", "expected 6 fields");
    BaselineRow r;
    r.key = f[0];
    r.metric = f[1];
    r.stat = f[2];
    try {
      r.baseline = f[3] == "nan" ? std::numeric_limits<double>::quiet_NaN() : std::stod(f[3]);
      r.tol = std::stod(f[4]);
    } catch (const std::exception&) {
      throw ConfigError(path, lineno, r.metric, "baseline and tol must be numbers");
    }
    r.why = f[5];
    b.rows.push_back(r);
  }
  return b;
}

void writeBaseline(const std::string& path, const RegressSuite& suite, const RegressCase& c,
                   const std::vector<BaselineRow>& rows) {
  std::ostringstream out;
  // The CASES file by name only: the same baseline whatever folder --update ran from.
  out << "# formsim regress baseline of case " << c.id << " ("
      << fs::path(suite.file).filename().string() << ").\n"
      << "# Written by `formsim regress CASES.yaml --update`; review the diff, do not edit.\n"
      << "# signature: " << caseSignature(c) << "\n"
      << kHeader << "\n";
  for (const BaselineRow& r : rows)
    out << CsvRecord()
               .add(r.key)
               .add(r.metric)
               .add(r.stat)
               .add(num(r.baseline))
               .add(num(r.tol))
               .add(r.why)
               .text()
        << '\n';
  fs::create_directories(fs::path(path).parent_path());
  const std::string text = out.str();
  writeAtomically(path, [&](const std::string& tmp) { writeFileBytes(tmp, text); });
}

std::string formatMoved(const CaseOutcome& o) {
  std::ostringstream os;
  char buf[512];
  std::snprintf(buf, sizeof buf, "  %-10s %-32s %-9s %14s %14s %12s %12s\n", "robot", "metric",
                "stat", "baseline", "now", "diff", "tolerance");
  os << buf;
  for (const MovedRow& m : o.moved) {
    const std::string now = m.now ? num(*m.now, 6) : std::string("missing");
    const std::string diff = m.now ? num(*m.now - m.row.baseline, 3) : std::string("");
    std::snprintf(buf, sizeof buf, "  %-10s %-32s %-9s %14s %14s %12s %12s  (%s)\n",
                  m.row.key.c_str(), m.row.metric.c_str(), m.row.stat.c_str(),
                  num(m.row.baseline, 6).c_str(), now.c_str(), diff.c_str(),
                  num(m.row.tol, 3).c_str(), m.row.why.c_str());
    os << buf;
  }
  return os.str();
}

std::string junitXml(const std::string& suite_name, const std::vector<CaseOutcome>& outcomes) {
  std::size_t failures = 0;
  double total = 0.0;
  for (const CaseOutcome& o : outcomes) {
    failures += o.moved.empty() ? 0 : 1;
    total += o.seconds;
  }
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<testsuites name=\"formsim regress\" tests=\"" << outcomes.size() << "\" failures=\""
     << failures << "\" errors=\"0\" time=\"" << num(total, 6) << "\">\n"
     << "  <testsuite name=\"" << xmlEscape(suite_name) << "\" tests=\"" << outcomes.size()
     << "\" failures=\"" << failures << "\" errors=\"0\" time=\"" << num(total, 6) << "\">\n";
  for (const CaseOutcome& o : outcomes) {
    os << "    <testcase classname=\"formsim.regress\" name=\"" << xmlEscape(o.id) << "\" time=\""
       << num(o.seconds, 6) << "\"";
    if (o.moved.empty()) {
      os << "/>\n";
      continue;
    }
    os << ">\n      <failure type=\"regression\" message=\"" << o.moved.size() << " of "
       << o.compared << " value(s) outside tolerance\">" << xmlEscape(formatMoved(o))
       << "</failure>\n    </testcase>\n";
  }
  os << "  </testsuite>\n</testsuites>\n";
  return os.str();
}

}  // namespace formsim
