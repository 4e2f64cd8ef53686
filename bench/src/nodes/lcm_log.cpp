#include "swimbench/bench/nodes/lcm_log.hpp"

namespace swimbench::bench {
namespace {

std::uint64_t big_endian(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

LcmLogReader::LcmLogReader(const std::string& path) : in_(path, std::ios::binary), path_(path) {
  if (!in_) throw LcmLogError(path + ": cannot open the log");
}

std::optional<LogEvent> LcmLogReader::next() {
  std::uint32_t window = 0;
  long scanned = 0;
  for (;;) {
    const int c = in_.get();
    if (c == std::char_traits<char>::eof()) {
      // Bytes after the last event that never formed a sync word: damage, or a cut-off write.
      if (scanned > 0) {
        skipped_ += scanned;
        truncated_ = true;
      }
      return std::nullopt;
    }
    window = (window << 8) | static_cast<std::uint32_t>(c);
    ++scanned;
    if (window != kSyncWord) continue;
    const std::streampos after_sync = in_.tellg();
    unsigned char header[24];
    if (!in_.read(reinterpret_cast<char*>(header), sizeof header)) {
      truncated_ = true;
      return std::nullopt;
    }
    LogEvent e;
    e.eventnum = static_cast<std::int64_t>(big_endian(header, 8));
    e.utime = static_cast<std::int64_t>(big_endian(header + 8, 8));
    const auto channel_len = static_cast<std::int32_t>(big_endian(header + 16, 4));
    const auto data_len = static_cast<std::int32_t>(big_endian(header + 20, 4));
    if (channel_len <= 0 || channel_len > kMaxChannel || data_len < 0 || data_len > kMaxData) {
      // Not an event header (a sync word inside damaged bytes): keep scanning just after it.
      in_.clear();
      in_.seekg(after_sync);
      continue;
    }
    e.channel.resize(static_cast<std::size_t>(channel_len));
    e.data.resize(static_cast<std::size_t>(data_len));
    if (!in_.read(e.channel.data(), channel_len) ||
        !in_.read(reinterpret_cast<char*>(e.data.data()), data_len)) {
      truncated_ = true;
      return std::nullopt;
    }
    skipped_ += scanned - 4;
    ++events_;
    return e;
  }
}

std::string LcmLogReader::summary() const {
  std::string s = path_ + ": " + std::to_string(events_) + " events";
  if (skipped_ > 0) s += ", " + std::to_string(skipped_) + " damaged bytes skipped";
  if (truncated_) s += ", ends inside an event (cut off)";
  return s;
}

}  // namespace swimbench::bench
