#pragma once
// Reading lcm-logger's event logs. The format is LCM's own (a sync word, event number,
// timestamp, channel and data lengths, all big-endian); this reader is strict where LCM 1.3.1's
// asserts or allocates whatever a corrupt length says: a damaged stretch is skipped to the next
// sync word and counted, a truncated last event is reported, and nothing before it is lost.
#include <cstdint>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swimbench::bench {

class LcmLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LogEvent {
  std::int64_t eventnum = 0;
  std::int64_t utime = 0;  // when the logger received it, microseconds since the epoch
  std::string channel;
  std::vector<std::uint8_t> data;
};

class LcmLogReader {
 public:
  static constexpr std::uint32_t kSyncWord = 0xEDA1DA01;
  static constexpr std::int32_t kMaxChannel = 256;            // LCM's own channel limit is 63
  static constexpr std::int32_t kMaxData = 64 * 1024 * 1024;  // far above any message we send

  explicit LcmLogReader(const std::string& path);  // throws LcmLogError if it cannot open
  std::optional<LogEvent> next();

  long events() const { return events_; }
  long skipped_bytes() const { return skipped_; }  // bytes between events that were not one
  bool truncated() const { return truncated_; }    // the file ends inside an event
  std::string summary() const;

 private:
  std::ifstream in_;
  std::string path_;
  long events_ = 0, skipped_ = 0;
  bool truncated_ = false;
};

}  // namespace swimbench::bench
