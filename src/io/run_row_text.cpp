#include "io/run_row_text.hpp"

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace formsim {

namespace {

std::string escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '%' || c == '\t' || c == '\n' || c == '\r') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

std::string unescape(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::strtol(std::string(s.substr(i + 1, 2)).c_str(), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string hexDouble(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

bool parseDouble(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

bool parseU64(const std::string& s, std::uint64_t& v) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return false;
  v = std::strtoull(s.c_str(), nullptr, 10);
  return true;
}

std::vector<std::string> splitTabs(std::string_view s) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == '\t') {
      parts.emplace_back(s.substr(start, i - start));
      start = i + 1;
    }
  return parts;
}

std::string shortNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string runRowRecord(const RunRow& row) {
  std::string out = "run\t" + std::to_string(row.index) + '\t' + std::to_string(row.seed) + '\t' +
                    escape(toString(row.status)) + '\t' + hexDouble(row.wall_time) + '\t' +
                    std::to_string(row.ticks) + '\t' + escape(row.message) + '\t' +
                    std::to_string(row.metrics.size());
  for (const auto& [k, v] : row.metrics) out += '\t' + escape(k) + '\t' + hexDouble(v);
  return out;
}

std::optional<RunRow> parseRunRowRecord(std::string_view text) {
  const std::vector<std::string> f = splitTabs(text);
  RunRow row;
  if (f.size() < 7 || f[0] != "run") return std::nullopt;
  // The ticks follow the wall time; a journal from before formsim recorded them lacks that
  // field (then the ticks read 0, unknown). The field count's parity tells the two apart:
  // 8 + 2 count with the ticks, 7 + 2 count without.
  const bool with_ticks = f.size() % 2 == 0;
  const std::size_t head = with_ticks ? 8 : 7;
  std::uint64_t count = 0;
  if (!parseU64(f[1], row.index) || !parseU64(f[2], row.seed) ||
      !parseDouble(f[4], row.wall_time) || (with_ticks && !parseU64(f[5], row.ticks)) ||
      f.size() < head || !parseU64(f[head - 1], count) || count > (f.size() - head) / 2 ||
      f.size() != head + 2 * count)
    return std::nullopt;
  const std::optional<RunStatus> status = parseRunStatus(unescape(f[3]));
  if (!status) return std::nullopt;
  row.status = *status;
  row.message = unescape(f[head - 2]);
  for (std::size_t i = 0; i < count; ++i) {
    double v = 0.0;
    if (!parseDouble(f[head + 1 + 2 * i], v)) return std::nullopt;
    row.metrics[unescape(f[head + 2 * i])] = v;
  }
  return row;
}

std::string runRowParams(const SweepTable& table, const RunRow& row) {
  std::string s;
  for (std::size_t k = 0; k < table.param_keys.size() && k < row.params.size(); ++k)
    s += (s.empty() ? "" : " ") + table.param_keys[k] + "=" +
         (row.params[k].numeric ? shortNumber(row.params[k].number) : row.params[k].text);
  return s;
}

std::string runRowSummary(const SweepTable& table, const RunRow& row) {
  char head[64];
  std::snprintf(head, sizeof head, "%5llu %5llu %-7s ", static_cast<unsigned long long>(row.index),
                static_cast<unsigned long long>(row.seed),
                std::string(toString(row.status)).c_str());
  std::string line = head + runRowParams(table, row);
  if (!table.param_keys.empty()) line += ": ";
  // One line whatever the message holds (a child's stderr, an exception's text).
  for (const char c : row.message)
    line += c == '\n' ? std::string("\\n") : c == '\r' || c == '\t' ? " " : std::string(1, c);
  return line;
}

}  // namespace formsim
