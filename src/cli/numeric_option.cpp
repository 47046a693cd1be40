#include "cli/numeric_option.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace formsim::cli {

namespace {

// The first flag name of an option spec "-j,--jobs" as CLI11 prints it, for messages.
std::string flagOf(const std::string& name) {
  const std::size_t comma = name.find(',');
  return comma == std::string::npos ? name : name.substr(comma + 1);
}

[[noreturn]] void reject(const std::string& flag, const std::string& text, const std::string& what,
                         const std::string& range) {
  throw CLI::ValidationError(flag, "'" + text + "' is not " + what + " from " + range);
}

}  // namespace

std::uint64_t parseInteger(const std::string& flag, const std::string& text,
                           const IntegerRange& range) {
  bool digits = !text.empty();
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  // from_chars refuses a value above 2^64 - 1 (result_out_of_range) instead of wrapping.
  if (!digits || std::from_chars(text.data(), end, v).ec != std::errc() || v < range.min ||
      v > range.max)
    reject(flag, text, "an integer", range.text);
  return v;
}

double parseSeconds(const std::string& flag, const std::string& text, const SecondsRange& range) {
  return parseDecimal(flag, text, range, "a number of seconds");
}

double parseDecimal(const std::string& flag, const std::string& text, const SecondsRange& range,
                    const std::string& what) {
  // Decimal only: from_chars in general format also reads "nan" and "inf", which the range
  // check below refuses; a leading '+' or space is not read at all.
  double v = NAN;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v, std::chars_format::general);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v) || v < range.min ||
      v > range.max)
    reject(flag, text, what, range.text);
  return v;
}

CLI::Option* addIntegerOption(CLI::App& cmd, const std::string& name,
                              std::optional<std::uint64_t>& target, IntegerRange range,
                              const std::string& description) {
  const std::string flag = flagOf(name);
  return cmd
      .add_option_function<std::string>(
          name,
          [&target, flag, range](const std::string& text) {
            target = parseInteger(flag, text, range);
          },
          description + " (" + range.text + ")")
      ->type_name("INT");
}

CLI::Option* addIntegerOption(CLI::App& cmd, const std::string& name, std::size_t& target,
                              IntegerRange range, const std::string& description) {
  const std::string flag = flagOf(name);
  return cmd
      .add_option_function<std::string>(
          name,
          [&target, flag, range](const std::string& text) {
            target = static_cast<std::size_t>(parseInteger(flag, text, range));
          },
          description + " (" + range.text + ")")
      ->type_name("INT");
}

CLI::Option* addSecondsOption(CLI::App& cmd, const std::string& name, double& target,
                              SecondsRange range, const std::string& description) {
  const std::string flag = flagOf(name);
  return cmd
      .add_option_function<std::string>(
          name,
          [&target, flag, range](const std::string& text) {
            target = parseSeconds(flag, text, range);
          },
          description + " (" + range.text + ")")
      ->type_name("SECONDS");
}

CLI::Option* addDecimalOption(CLI::App& cmd, const std::string& name, double& target,
                              SecondsRange range, const std::string& what,
                              const std::string& description) {
  const std::string flag = flagOf(name);
  return cmd
      .add_option_function<std::string>(
          name,
          [&target, flag, range, what](const std::string& text) {
            target = parseDecimal(flag, text, range, what);
          },
          description + " (" + range.text + ")")
      ->type_name("NUMBER");
}

}  // namespace formsim::cli
