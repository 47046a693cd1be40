// The one error type for bad input. It carries where the problem is (file, line, dotted key) so
// that every front end can print the same clear message and exit with code 2.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace formsim {

class ConfigError : public std::runtime_error {
 public:
  /// `file` may be "--set" or "" when unknown; `line` is 1-based, 0 when unknown.
  ConfigError(std::string file, int line, std::string key, std::string message)
      : std::runtime_error(format(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)),
        message_(std::move(message)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  // Built with a stream: GCC 12's -Wrestrict misfires on chained std::string operator+.
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
    std::ostringstream out;
    if (!file.empty()) out << file;
    if (line > 0) out << ':' << line;
    if (!file.empty() || line > 0) out << ": ";
    if (!key.empty()) out << "key '" << key << "': ";
    out << message;
    return out.str();
  }

  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

}  // namespace formsim
