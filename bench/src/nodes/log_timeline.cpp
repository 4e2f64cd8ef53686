#include "swimbench/bench/nodes/log_timeline.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "swimbench/bench/nodes/lcm_log.hpp"
#include "swimbench/bench/nodes/node_log.hpp"
#include "swimbench/drivers/frame_text.hpp"

namespace swimbench::bench {
namespace {

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

bool wanted(std::int64_t t, const TimelineOptions& o) {
  return t >= o.from_utime && t <= o.to_utime;
}

// A node log: a line without a stamp (a report's second line, say) belongs to the line before.
std::string read_node_log(const std::string& path, const TimelineOptions& o,
                          std::vector<TimelineEntry>& out) {
  std::ifstream in(path);
  std::string line;
  long placed = 0, continued = 0, unplaced = 0;
  std::int64_t last = INT64_MIN;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::string text = line;
    const auto t = node::parse_wall_clock_stamp(line);
    if (t) {
      last = *t;
      text = line.size() > 28 ? line.substr(28) : "";
    } else if (last == INT64_MIN) {
      ++unplaced;
      continue;
    }
    if (!wanted(last, o)) continue;
    out.push_back({last, file_name(path), text});
    ++placed;
    if (!t) ++continued;
  }
  std::string note = file_name(path) + ": node log, " + std::to_string(placed) + " lines placed";
  if (continued > 0)
    note += ", " + std::to_string(continued) + " without a stamp placed after the line before";
  if (unplaced > 0) note += ", " + std::to_string(unplaced) + " before the first stamp left out";
  return note;
}

std::string read_lcm_log(const std::string& path, const TimelineOptions& o,
                         std::vector<TimelineEntry>& out) {
  LcmLogReader reader(path);
  long placed = 0;
  while (auto e = reader.next()) {
    if (!wanted(e->utime, o) || (!o.channels.empty() && o.channels.count(e->channel) == 0))
      continue;
    out.push_back({e->utime, file_name(path),
                   e->channel + " (" + std::to_string(e->data.size()) + " bytes)"});
    ++placed;
  }
  return reader.summary() + ", " + std::to_string(placed) + " placed";
}

std::string read_candump_log(const std::string& path, const TimelineOptions& o,
                             std::vector<TimelineEntry>& out) {
  std::ifstream in(path);
  std::string line, error;
  long placed = 0, refused = 0;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    drivers::CandumpRecord r;
    if (!drivers::parse_candump_line(line, r, error)) {
      ++refused;
      continue;
    }
    const std::int64_t t = r.seconds * 1000000 + r.microseconds;
    if (!wanted(t, o)) continue;
    const std::size_t close = line.find(')');
    out.push_back({t, file_name(path), line.substr(line.find_first_not_of(' ', close + 1))});
    ++placed;
  }
  std::string note =
      file_name(path) + ": candump log, " + std::to_string(placed) + " frames placed";
  if (refused > 0)
    note += ", " + std::to_string(refused) + " lines not in candump -l syntax skipped";
  return note;
}

}  // namespace

LogKind detect_log_kind(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TimelineError(path + ": cannot open");
  unsigned char head[4] = {0, 0, 0, 0};
  in.read(reinterpret_cast<char*>(head), 4);
  if (in.gcount() == 4 && head[0] == 0xED && head[1] == 0xA1 && head[2] == 0xDA && head[3] == 0x01)
    return LogKind::kLcm;
  in.clear();
  in.seekg(0);
  std::string line, error;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (node::parse_wall_clock_stamp(line)) return LogKind::kNode;
    drivers::CandumpRecord r;
    if (drivers::parse_candump_line(line, r, error)) return LogKind::kCandump;
    break;
  }
  throw TimelineError(path +
                      ": not a node log (stamped lines), an lcm-logger log or a candump -l log");
}

Timeline merge_logs(const std::vector<std::string>& paths, const TimelineOptions& options) {
  Timeline t;
  for (const std::string& path : paths) {
    switch (detect_log_kind(path)) {
      case LogKind::kNode:
        t.notes.push_back(read_node_log(path, options, t.entries));
        break;
      case LogKind::kLcm:
        try {
          t.notes.push_back(read_lcm_log(path, options, t.entries));
        } catch (const LcmLogError& e) {
          throw TimelineError(e.what());
        }
        break;
      case LogKind::kCandump:
        t.notes.push_back(read_candump_log(path, options, t.entries));
        break;
    }
  }
  std::stable_sort(
      t.entries.begin(), t.entries.end(),
      [](const TimelineEntry& a, const TimelineEntry& b) { return a.utime < b.utime; });
  return t;
}

std::optional<std::int64_t> parse_time_argument(const std::string& text) {
  if (text.empty()) return std::nullopt;
  if (text.size() >= 20 && text.back() == 'Z' && text[10] == 'T') {
    // A stamp with fewer decimals (or none): 2026-12-19T17:41:19Z, 2026-12-19T17:41:19.9Z.
    std::string fraction =
        text.size() > 20 && text[19] == '.' ? text.substr(20, text.size() - 21) : std::string();
    if (text.size() != 20 && (text[19] != '.' || fraction.empty() || fraction.size() > 6))
      return std::nullopt;
    fraction.resize(6, '0');
    return node::parse_wall_clock_stamp(text.substr(0, 19) + "." + fraction + "Z");
  }
  char* end = nullptr;
  errno = 0;
  const double seconds = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(seconds) || seconds < 0 ||
      seconds > 1e11)
    return std::nullopt;
  return static_cast<std::int64_t>(std::llround(seconds * 1e6));
}

}  // namespace swimbench::bench
