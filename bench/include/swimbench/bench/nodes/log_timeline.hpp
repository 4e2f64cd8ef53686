#pragma once
// One time axis for what a session left behind: node logs (lines stamped by nodes/node_log.hpp,
// or kept by the launcher), lcm-logger logs and candump -l logs, merged in time order, so that an
// operator sees what the bench asked, what the nodes said and what went over the bus around an
// event. All three carry wall-clock time (UTC), so they line up across processes on one machine
// (and across machines as far as their clocks agree).
#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace swimbench::bench {

class TimelineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class LogKind { kNode, kLcm, kCandump };

// By its content: LCM's sync word first, a stamped line, or a candump -l line first (blank lines
// skipped). Throws TimelineError naming the file if it is none of them or cannot be read.
LogKind detect_log_kind(const std::string& path);

struct TimelineEntry {
  std::int64_t utime = 0;  // microseconds since the epoch
  std::string source;      // the file's name
  std::string text;        // the line without its stamp; for an LCM event, channel and size
};

struct TimelineOptions {
  std::int64_t from_utime = INT64_MIN, to_utime = INT64_MAX;
  std::set<std::string> channels;  // LCM channels to show; empty: all
};

struct Timeline {
  std::vector<TimelineEntry> entries;  // in time order; equal times keep the files' order
  std::vector<std::string> notes;      // per file: what was read, and what could not be placed
};

// Throws TimelineError for a file it cannot read or recognise; damage inside a file (a broken
// line, a damaged LCM event) is skipped, counted in the notes, and the rest still placed.
Timeline merge_logs(const std::vector<std::string>& paths, const TimelineOptions& options);

// "2026-12-19T17:40:01.123456Z" or seconds since the epoch ("1797701201.5"); nullopt otherwise.
std::optional<std::int64_t> parse_time_argument(const std::string& text);

}  // namespace swimbench::bench
