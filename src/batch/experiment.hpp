// Experiment files: a base scenario, swept keys, seeds and break criteria -> a numbered list of
// runs. The schema and the expansion order are documented in docs/batch.md; every error names
// the file, the line and the key, as scenario errors do.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "io/sweep_file.hpp"
#include "scenario/loader.hpp"
#include "sim/spec.hpp"

namespace formsim {

/// A swept key and its values, in file order.
struct SweepAxis {
  std::string key;  ///< dotted, as in --set
  std::vector<SweepValue> values;
  int line = 0;  ///< where the axis is written, for errors
};

/// A bound on one metric: the run is broken when the metric is below `below` or above `above`.
struct MetricBound {
  std::string robot;
  std::string metric;
  std::optional<double> below;
  std::optional<double> above;
  /// What a hit is reported as (`cause:`): collision, lost_formation or metric_bound.
  BreakCause cause = BreakCause::metric_bound;
  int line = 0;  ///< where the bound is written, for errors
  std::string name() const { return robot + "/" + metric; }
};

/// When a run that completed counts as broken (docs/batch.md, "Statuses").
struct BreakCriteria {
  double timeout = 0.0;          ///< wall seconds per run, 0 = none; e.g. 600
  bool never_finished = false;   ///< ended by the duration, not by every controller finishing
  bool collision = false;        ///< any robot's `collisions` metric > 0
  bool never_localized = false;  ///< a robot's time_to_localize is infinite (AMCL never localized)
  std::vector<MetricBound> bounds;
};

/// Changes to an experiment given on the command line; they become part of the resolved
/// experiment (and so of its hash).
struct ExperimentOptions {
  std::optional<std::size_t> seeds;  ///< replaces `seeds:` by 1..N
  std::vector<std::string> sets;     ///< "dotted.key=value", appended to `set:`
  bool strict = false;               ///< LoadOptions::strict for every scenario loaded
};

/// The seeds of an experiment: 1..N (`seeds: N` or --seeds N), kept as the count alone so that
/// the documented maximum of 10^7 seeds costs nothing until a run needs one, or a list as
/// written (which the file itself already holds).
struct Seeds {
  std::uint64_t count = 1;          ///< seeds 1..count, when `list` is empty
  std::vector<std::uint64_t> list;  ///< explicit seeds in file order; empty for 1..count

  std::size_t size() const { return list.empty() ? static_cast<std::size_t>(count) : list.size(); }
  /// Seed number i (0-based) of the expansion.
  std::uint64_t operator[](std::size_t i) const { return list.empty() ? i + 1 : list[i]; }
  bool operator==(const std::vector<std::uint64_t>& seeds) const;
};

/// Where run `index` sits in the expansion.
struct RunPoint {
  std::size_t index = 0;
  std::size_t combination = 0;  ///< which parameter combination (grid x zip)
  std::uint64_t seed = 0;
};

/// A loaded, validated experiment. Immutable once loaded.
struct Experiment {
  std::string file;              ///< the experiment file as given
  std::string name;              ///< `name:`, default the file's stem
  std::string base;              ///< `base:` as written
  std::string base_file;         ///< `base:` resolved against the experiment file's folder
  std::vector<std::string> set;  ///< fixed overrides "key=value", file order then --set
  std::vector<SweepAxis> grid;   ///< cartesian product, file order, last axis fastest
  std::vector<SweepAxis> zip;    ///< paired lists of equal length
  Seeds seeds;
  BreakCriteria criteria;
  std::string resolved_yaml;  ///< canonical text: ranges expanded, defaults filled
  std::string base_yaml;      ///< the base scenario (with `set:`) resolved by the loader
  /// The base scenario file as parsed, once per experiment: every combination is loaded from a
  /// copy of this tree, never from the file again.
  ParsedScenario base_scenario;
  /// The base scenario's plugins, resolved (a swept value cannot name plugins).
  std::vector<std::string> plugins;
  std::uint64_t hash = 0;  ///< FNV-1a 64 of resolved_yaml + base_yaml
  bool strict = false;     ///< ExperimentOptions::strict (not part of the hash)

  std::string hashHex() const;
  std::size_t combinationCount() const;
  std::size_t runCount() const { return combinationCount() * seeds.size(); }
  /// Swept keys in column order: grid axes, then zip axes.
  std::vector<std::string> sweptKeys() const;
  /// True when every value of swept key `k` (in sweptKeys() order) is a number.
  std::vector<bool> numericKeys() const;
  RunPoint point(std::size_t index) const;
  /// The values of the swept keys for a combination, in sweptKeys() order.
  std::vector<SweepValue> values(std::size_t combination) const;
  /// set + the combination's sweep values, as loader overrides.
  std::vector<std::string> overrides(std::size_t combination) const;
};

/// Reads and validates an experiment file, including its base scenario with `set:` applied;
/// the base scenario's warnings go to stderr.
/// Throws ConfigError (file:line: key '...': message).
Experiment loadExperiment(const std::string& file, const ExperimentOptions& options,
                          ControllerRegistry& registry);

/// The scenario of one parameter combination (seed left at the base's), from a copy of the
/// experiment's parsed base with set: and the combination's values applied. Errors from a swept
/// value are reported at its line in the experiment file and name the combination.
ScenarioSpec loadCombination(const Experiment& experiment, std::size_t combination,
                             ControllerRegistry& registry);

/// The combinations that together hold every swept value once: the first combination, and each
/// other value of each axis (a zip group counting as one axis) with every other axis at its
/// first value. 1 + sum(|axis| - 1) of them, in increasing order, instead of the product.
std::vector<std::size_t> valueCombinations(const Experiment& experiment);

/// Loads the valueCombinations, so that a bad swept key or value fails the sweep before any run,
/// at its line in the experiment file, without loading every combination.
void checkSweptValues(const Experiment& experiment, ControllerRegistry& registry);

/// Loads the scenario of every parameter combination (loadCombination for each, in order).
std::vector<ScenarioSpec> loadCombinations(const Experiment& experiment,
                                           ControllerRegistry& registry);

/// Values of an inclusive range, computed in decimal from the numbers as written (e.g. "0.40",
/// "-0.05", "1e-3"): count = round((stop - start) / step) + 1, value i = the double nearest to
/// the decimal start + i * step, and the last value is stop itself when the range reaches it
/// within 1e-9 of a step. So 0.40 -> 0.10 by -0.05 gives the doubles 0.4, 0.35, ..., 0.1 that
/// the literals denote. Throws std::invalid_argument when step is 0, points away from stop, does
/// not land on stop (within 1e-9 of a step), gives more than 10^7 values, or needs more than 18
/// significant digits at the step's precision (its values would not be distinct doubles).
std::vector<double> rangeValues(const std::string& start, const std::string& stop,
                                const std::string& step);

/// The same for numbers given as doubles: each stands for its shortest decimal (exactText).
std::vector<double> rangeValues(double start, double stop, double step);

}  // namespace formsim
