// Numeric command-line values, read strictly by one parser: every numeric flag of every command
// accepts plain decimal text in its documented range and nothing else, so that `--seed -5`,
// `-j -1` or `--checkpoint nan` are usage errors (exit 2) naming the flag and the range instead
// of being ignored, wrapped or clamped (CLI11's own conversion takes "-1" for a size_t as
// 2^64 - 1, "010" as octal and "nan" as a number).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace formsim::cli {

/// The largest seed: the scenario and experiment files read seeds as YAML numbers, which hold
/// integers exactly up to 2^53 - 1, and a --seed must mean the same as a `seed:` written there.
inline constexpr std::uint64_t kMaxSeed = 9007199254740991ULL;

/// An integer range with its documented spelling, e.g. {1, 10000000, "1 to 10^7"}.
struct IntegerRange {
  std::uint64_t min = 0;
  std::uint64_t max = 0;
  std::string text;  ///< how the range is named in messages, e.g. "0 (every core) to 1024"
};

/// Worker threads of sweep and regress: 0 means one per core; more than 1024 is a typo, not a
/// machine (each thread is created up front).
inline const IntegerRange kJobs{0, 1024, "0 (every core) to 1024"};

/// A range of seconds [min, max]; NaN and infinities are never in it.
struct SecondsRange {
  double min = 0.0;
  double max = 0.0;
  std::string text;
};

/// `text` as an integer in `range`: decimal digits only (no sign, space, exponent, hex or
/// octal). Throws CLI::ValidationError("FLAG: 'TEXT' is not an integer from RANGE").
std::uint64_t parseInteger(const std::string& flag, const std::string& text,
                           const IntegerRange& range);

/// `text` as a finite decimal number of seconds in `range` (e.g. "60", "0.5", "1e3"). Throws
/// CLI::ValidationError naming the flag and the range.
double parseSeconds(const std::string& flag, const std::string& text, const SecondsRange& range);

/// `text` as a finite decimal number in `range`, any unit; `what` names it in the message
/// ("a number of metres"). parseSeconds is this with "a number of seconds".
double parseDecimal(const std::string& flag, const std::string& text, const SecondsRange& range,
                    const std::string& what);

/// Adds an option whose value goes through parseInteger into `target` (set only when given).
CLI::Option* addIntegerOption(CLI::App& cmd, const std::string& name,
                              std::optional<std::uint64_t>& target, IntegerRange range,
                              const std::string& description);

/// The same for a std::size_t that keeps its default when the option is absent.
CLI::Option* addIntegerOption(CLI::App& cmd, const std::string& name, std::size_t& target,
                              IntegerRange range, const std::string& description);

/// Adds an option whose value goes through parseSeconds into `target`.
CLI::Option* addSecondsOption(CLI::App& cmd, const std::string& name, double& target,
                              SecondsRange range, const std::string& description);

/// Adds an option whose value goes through parseDecimal into `target`.
CLI::Option* addDecimalOption(CLI::App& cmd, const std::string& name, double& target,
                              SecondsRange range, const std::string& what,
                              const std::string& description);

}  // namespace formsim::cli
