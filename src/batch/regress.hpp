// formsim regress: regression cases that guard behaviour, not one trajectory (docs/regression.md).
// A CASES.yaml names scenarios; each case is `deterministic` (one run, every metric compared with
// a tight rule) or `ensemble` (members runs with seeds first_seed + i and starts jittered by up to
// start_jitter: mean and quantiles of each metric compared with tolerances from the ensemble's own
// standard error). Baselines are CSV files beside CASES.yaml, written only by --update.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace formsim {

enum class RegressMode { kDeterministic, kEnsemble };

/// A tolerance rule; the first whose globs match the case id and the metric applies. It is the
/// whole tolerance of a deterministic value and the floor of an ensemble statistic's.
struct ToleranceRule {
  std::string name;
  std::string case_glob = "*";
  std::string metric_glob = "*";
  std::optional<RegressMode> mode;  ///< only cases of this mode; nullopt: every case
  bool relative = false;            ///< rel: tol * |baseline|, else abs: tol
  double tol = 0.0;
  std::string why;
};

struct EnsembleSettings {
  std::size_t members = 20;
  /// Standard errors allowed between two ensembles of the same behaviour (docs/regression.md).
  double k = 4.0;
  std::vector<double> quantiles{0.1, 0.5, 0.9};
  double start_jitter = 1e-4;  ///< m, uniform in [-a, a] on every robot's start x and y
};

struct RegressCase {
  std::string id;
  std::string scenario;          ///< as written, relative to CASES.yaml
  std::string scenario_path;     ///< resolved
  std::vector<std::string> set;  ///< --set overrides of the case
  std::optional<std::uint64_t> seed;
  RegressMode mode = RegressMode::kDeterministic;
  EnsembleSettings ensemble;
  int line = 0;
};

struct RegressSuite {
  std::string file;           ///< CASES.yaml as given
  std::string baselines_dir;  ///< resolved
  std::vector<ToleranceRule> rules;
  std::vector<RegressCase> cases;
};

/// Reads and checks CASES.yaml. Throws ConfigError (file:line:key) for bad input.
RegressSuite loadRegressSuite(const std::string& file);

/// (robot, metric) -> one value per member, in member order.
using RegressSamples = std::map<std::pair<std::string, std::string>, std::vector<double>>;

/// Runs the case (all members on `jobs` threads, 0 = every core; the samples do not depend on
/// it) with `extra_set` overrides after the case's own.
RegressSamples runRegressCase(const RegressCase& c, const std::vector<std::string>& extra_set,
                              std::size_t jobs);

/// One compared number: a metric's value (deterministic) or one statistic of it (ensemble).
struct BaselineRow {
  std::string key;     ///< robot
  std::string metric;  ///< e.g. formation_error_mean
  std::string stat;    ///< value | mean | p10 | p50 | ...
  double baseline = 0.0;
  double tol = 0.0;  ///< absolute
  std::string why;
};

struct Baseline {
  std::string signature;  ///< what the case was when written; a changed case needs --update
  std::vector<BaselineRow> rows;
};

/// The text that identifies a case's definition (mode, members, seeds, jitter, k, set, ...).
std::string caseSignature(const RegressCase& c);

/// Statistics of the samples with their tolerances, as --update writes them.
std::vector<BaselineRow> baselineRows(const RegressSuite& suite, const RegressCase& c,
                                      const RegressSamples& samples);

struct MovedRow {
  BaselineRow row;
  std::optional<double> now;  ///< nullopt: missing from the run
};

struct CaseOutcome {
  std::string id;
  std::size_t compared = 0;
  std::vector<MovedRow> moved;
  std::vector<std::string> notes;  ///< e.g. new metrics not in the baseline
  double seconds = 0.0;
};

/// Compares fresh statistics (baselineRows of a new run) with the baseline.
CaseOutcome compareWithBaseline(const std::string& id, const Baseline& baseline,
                                const std::vector<BaselineRow>& now);

std::string baselinePath(const RegressSuite& suite, const RegressCase& c);
/// Throws ConfigError for a missing or malformed file (line and column named).
Baseline readBaseline(const std::string& path);
/// Written with writeAtomically.
void writeBaseline(const std::string& path, const RegressSuite& suite, const RegressCase& c,
                   const std::vector<BaselineRow>& rows);

/// The table of what moved: metric, stat, baseline, now, difference, tolerance.
std::string formatMoved(const CaseOutcome& outcome);
/// A JUnit XML report: one testsuite, one testcase per case, a <failure> per failed case.
std::string junitXml(const std::string& suite_name, const std::vector<CaseOutcome>& outcomes);

// Statistics (pure, tested in tests/batch/regress_test.cpp).
/// Quantile q of sorted values, linear between order statistics (Hyndman-Fan type 7).
double quantileOf(const std::vector<double>& sorted, double q);
/// Distribution-free standard error of quantile q: half the spread between the values at ranks
/// n q -/+ sqrt(n q (1 - q)), one binomial standard deviation of the rank either side.
double quantileStandardError(const std::vector<double>& sorted, double q);
/// "p10" for 0.1, "p50" for 0.5, "p2.5" for 0.025.
std::string quantileName(double q);

}  // namespace formsim
