#include "swimbench/bench/nodes/node_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace swimbench::bench::node {
namespace {

std::atomic<int>& threshold() {
  static std::atomic<int> level{static_cast<int>(LogLevel::info)};
  return level;
}
std::atomic<int>& file_descriptor() {
  static std::atomic<int> fd{-1};
  return fd;
}

void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t k = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return;  // a log that cannot be written must not stop the node
    done += static_cast<std::size_t>(k);
  }
}

int digits(std::string_view s, std::size_t at, std::size_t n) {
  int v = 0;
  for (std::size_t i = at; i < at + n; ++i) {
    if (i >= s.size() || s[i] < '0' || s[i] > '9') return -1;
    v = v * 10 + (s[i] - '0');
  }
  return v;
}

}  // namespace

std::optional<LogLevel> parse_log_level(std::string_view word) {
  if (word == "debug") return LogLevel::debug;
  if (word == "info") return LogLevel::info;
  if (word == "warn") return LogLevel::warn;
  if (word == "error") return LogLevel::error;
  return std::nullopt;
}

const char* log_level_name(LogLevel level) {
  switch (level) {
    case LogLevel::debug:
      return "DEBUG";
    case LogLevel::info:
      return "INFO";
    case LogLevel::warn:
      return "WARN";
    case LogLevel::error:
      return "ERROR";
  }
  return "INFO";
}

void set_log_level(LogLevel level) {
  threshold() = static_cast<int>(level);
}

void open_log_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(path + ": cannot open the log file: " + std::strerror(errno));
  const int old = file_descriptor().exchange(fd);
  if (old >= 0) ::close(old);
}

std::string wall_clock_stamp(std::chrono::system_clock::time_point t) {
  const auto us =
      std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch()).count();
  const std::time_t seconds = static_cast<std::time_t>(us / 1000000 - (us % 1000000 < 0 ? 1 : 0));
  const long micro = static_cast<long>(us - static_cast<long long>(seconds) * 1000000);
  std::tm utc{};
  ::gmtime_r(&seconds, &utc);
  char buf[96];  // room for any int the fields could hold, as the compiler checks
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%06ldZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, micro);
  return buf;
}

std::optional<std::int64_t> parse_wall_clock_stamp(std::string_view s) {
  // YYYY-MM-DDTHH:MM:SS.uuuuuuZ, 27 characters, nothing else accepted
  if (s.size() < 27 || s[4] != '-' || s[7] != '-' || s[10] != 'T' || s[13] != ':' || s[16] != ':' ||
      s[19] != '.' || s[26] != 'Z')
    return std::nullopt;
  std::tm utc{};
  utc.tm_year = digits(s, 0, 4) - 1900;
  utc.tm_mon = digits(s, 5, 2) - 1;
  utc.tm_mday = digits(s, 8, 2);
  utc.tm_hour = digits(s, 11, 2);
  utc.tm_min = digits(s, 14, 2);
  utc.tm_sec = digits(s, 17, 2);
  const int micro = digits(s, 20, 6);
  if (utc.tm_year < 0 || utc.tm_mon < 0 || utc.tm_mon > 11 || utc.tm_mday < 1 || utc.tm_mday > 31 ||
      utc.tm_hour < 0 || utc.tm_hour > 23 || utc.tm_min < 0 || utc.tm_min > 59 || utc.tm_sec < 0 ||
      utc.tm_sec > 60 || micro < 0)
    return std::nullopt;
  return static_cast<std::int64_t>(::timegm(&utc)) * 1000000 + micro;
}

void log_text(LogLevel level, std::string_view text) {
  if (static_cast<int>(level) < threshold()) return;
  const std::string head =
      wall_clock_stamp(std::chrono::system_clock::now()) + " " + log_level_name(level) + " ";
  std::string lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    lines += head;
    lines.append(text.substr(start, end - start));
    lines += '\n';
    start = end + 1;
  }
  if (lines.empty()) return;
  write_all(2, lines);
  const int fd = file_descriptor();
  if (fd >= 0) write_all(fd, lines);
}

}  // namespace swimbench::bench::node
