#pragma once
// A node's log: every line stamped with the wall clock (UTC, microseconds) and a level, so that a
// node's log, an lcm-logger log (event times in microseconds since the epoch) and a candump -l log
// (seconds since the epoch) line up on one time axis (docs/tank-guide.md, "Logs that line up").
// A line goes to stderr and, once open_log_file() was called, to that file too; each in one
// write(), so lines from several threads or processes never interleave mid-line.
#include <chrono>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace swimbench::bench::node {

enum class LogLevel { debug = 0, info = 1, warn = 2, error = 3 };

// "debug", "info", "warn", "error"; nullopt for anything else.
std::optional<LogLevel> parse_log_level(std::string_view word);
const char* log_level_name(LogLevel level);  // "DEBUG", "INFO", "WARN", "ERROR"

// Lines below `level` are dropped (the default shows info and above).
void set_log_level(LogLevel level);
// Appends every following line to `path` as well; throws std::runtime_error if it cannot be opened.
void open_log_file(const std::string& path);

// 2026-12-19T17:40:01.123456Z
std::string wall_clock_stamp(std::chrono::system_clock::time_point t);
// The inverse, for lining logs up: microseconds since the epoch, or nullopt if `text` does not
// start with a stamp of that form.
std::optional<std::int64_t> parse_wall_clock_stamp(std::string_view text);

// Writes `text` as one stamped line per line it holds (a trailing newline is not a line).
void log_text(LogLevel level, std::string_view text);

// `node::warn() << "PLANT_RESET refused: " << why;` logs when the statement ends.
class LogLine {
 public:
  explicit LogLine(LogLevel level) : level_(level) {}
  ~LogLine() { log_text(level_, text_.str()); }
  LogLine(const LogLine&) = delete;
  LogLine& operator=(const LogLine&) = delete;
  template <class T>
  LogLine& operator<<(const T& v) {
    text_ << v;
    return *this;
  }
  std::ostream& stream() { return text_; }  // for code that writes a report to an ostream

 private:
  LogLevel level_;
  std::ostringstream text_;
};

inline LogLine info() {
  return LogLine(LogLevel::info);
}
inline LogLine warn() {
  return LogLine(LogLevel::warn);
}
inline LogLine error() {
  return LogLine(LogLevel::error);
}

}  // namespace swimbench::bench::node
