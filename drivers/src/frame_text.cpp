#include "swimbench/drivers/frame_text.hpp"

#include <cstdio>

namespace swimbench::drivers {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void append_hex(std::string& out, std::uint32_t value, int digits) {
  for (int i = digits - 1; i >= 0; --i) out.push_back(kHex[(value >> (4 * i)) & 0xF]);
}

bool fail(std::string& error, std::string message) {
  error = std::move(message);
  return false;
}

// Data bytes as pairs of hex digits, optionally separated by single dots.
bool parse_data(std::string_view text, CanFrame& frame, unsigned max_len, std::string& error) {
  unsigned n = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '.') {
      ++i;
      continue;
    }
    if (i + 1 >= text.size()) return fail(error, "odd number of hex digits in the data");
    const int hi = hex_value(text[i]);
    const int lo = hex_value(text[i + 1]);
    if (hi < 0 || lo < 0) return fail(error, "data is not hexadecimal");
    if (n >= max_len) {
      return fail(error, "more than " + std::to_string(max_len) + " data bytes");
    }
    frame.data[n++] = static_cast<std::uint8_t>(hi * 16 + lo);
    i += 2;
  }
  frame.len = static_cast<std::uint8_t>(n);
  return true;
}

}  // namespace

std::string format_frame_text(const CanFrame& frame) {
  std::string out;
  out.reserve(16 + 2 * frame.len);
  if (frame.error()) {
    append_hex(out, frame.id & (kCanEffMask | kCanErrFlag), 8);
  } else if (frame.extended()) {
    append_hex(out, frame.id & kCanEffMask, 8);
  } else {
    append_hex(out, frame.id & kCanSffMask, 3);
  }
  out.push_back('#');
  if (!frame.fd && frame.remote()) {
    out.push_back('R');
    if (frame.len > 0 && frame.len <= kCanMaxLen) out.push_back(kHex[frame.len]);
    return out;
  }
  if (frame.fd) {
    out.push_back('#');
    out.push_back(kHex[frame.flags & 0xF]);
  }
  const unsigned n = frame.len <= kCanFdMaxLen ? frame.len : kCanFdMaxLen;
  for (unsigned i = 0; i < n; ++i) append_hex(out, frame.data[i], 2);
  return out;
}

bool parse_frame_text(std::string_view text, CanFrame& frame, std::string& error) {
  frame = CanFrame{};
  const std::size_t hash = text.find('#');
  if (hash == std::string_view::npos) return fail(error, "no '#' between identifier and data");
  const std::string_view id_text = text.substr(0, hash);
  if (id_text.size() != 3 && id_text.size() != 8) {
    return fail(error, "identifier must have 3 (standard) or 8 (extended) hex digits");
  }
  std::uint32_t id = 0;
  for (char c : id_text) {
    const int v = hex_value(c);
    if (v < 0) return fail(error, "identifier is not hexadecimal");
    id = id * 16 + static_cast<std::uint32_t>(v);
  }
  if (id_text.size() == 3) {
    if (id > kCanSffMask) return fail(error, "standard identifier above 7FF");
    frame.id = id;
  } else {
    // As can-utils: an 8-digit identifier is extended unless it is an error frame. Only the
    // error flag may be spelled in the digits; EFF is implied, RTR is written as #R.
    if ((id & (kCanEffFlag | kCanRtrFlag)) != 0) {
      return fail(error,
                  "extended identifier above 1FFFFFFF (only the error flag 20000000 may be set)");
    }
    if ((id & kCanErrFlag) == 0) id |= kCanEffFlag;
    frame.id = id;
  }
  std::string_view rest = text.substr(hash + 1);
  if (!rest.empty() && rest.front() == '#') {
    if (frame.error()) return fail(error, "error frames are not CAN FD frames");
    frame.fd = true;
    if (rest.size() < 2) return fail(error, "CAN FD frame needs a flags digit after '##'");
    const int flags = hex_value(rest[1]);
    if (flags < 0) return fail(error, "CAN FD flags digit is not hexadecimal");
    if ((flags & ~kCanFdKnownFlags) != 0) return fail(error, "unknown CAN FD flags");
    frame.flags = static_cast<std::uint8_t>(flags);
    if (!parse_data(rest.substr(2), frame, kCanFdMaxLen, error)) return false;
    if (!valid_fd_length(frame.len)) {
      return fail(error, "CAN FD length " + std::to_string(frame.len) +
                             " is not one of 0..8, 12, 16, 20, 24, 32, 48, 64");
    }
    return true;
  }
  if (!rest.empty() && (rest.front() == 'R' || rest.front() == 'r')) {
    frame.id |= kCanRtrFlag;
    if (rest.size() == 1) return true;
    const int dlc = rest.size() == 2 ? hex_value(rest[1]) : -1;
    if (dlc < 0 || dlc > kCanMaxLen) return fail(error, "RTR length must be one digit 0..8");
    frame.len = static_cast<std::uint8_t>(dlc);
    return true;
  }
  return parse_data(rest, frame, kCanMaxLen, error);
}

std::string format_candump_line(const CandumpRecord& record) {
  char stamp[48];
  std::snprintf(stamp, sizeof stamp, "(%010lld.%06u) ", static_cast<long long>(record.seconds),
                static_cast<unsigned>(record.microseconds % 1000000U));
  std::string out = stamp;
  out += record.interface;
  out.push_back(' ');
  out += format_frame_text(record.frame);
  return out;
}

bool parse_candump_line(std::string_view line, CandumpRecord& record, std::string& error) {
  record = CandumpRecord{};
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (line.size() < 3 || line.front() != '(') return fail(error, "line does not start with '('");
  const std::size_t close = line.find(')');
  const std::size_t dot = line.find('.');
  if (close == std::string_view::npos || dot == std::string_view::npos || dot > close) {
    return fail(error, "timestamp is not (seconds.microseconds)");
  }
  const std::string_view secs = line.substr(1, dot - 1);
  const std::string_view usecs = line.substr(dot + 1, close - dot - 1);
  if (secs.empty() || secs.size() > 12 || usecs.size() != 6) {
    return fail(error, "timestamp is not (seconds.microseconds) with six fraction digits");
  }
  for (char c : secs) {
    if (c < '0' || c > '9') return fail(error, "timestamp seconds are not decimal");
    record.seconds = record.seconds * 10 + (c - '0');
  }
  for (char c : usecs) {
    if (c < '0' || c > '9') return fail(error, "timestamp microseconds are not decimal");
    record.microseconds = record.microseconds * 10 + static_cast<std::uint32_t>(c - '0');
  }
  std::string_view rest = line.substr(close + 1);
  if (rest.empty() || rest.front() != ' ') return fail(error, "no space after the timestamp");
  rest.remove_prefix(1);
  const std::size_t space = rest.find(' ');
  if (space == 0 || space == std::string_view::npos) {
    return fail(error, "no interface name and frame after the timestamp");
  }
  record.interface = std::string(rest.substr(0, space));
  std::string_view frame_text = rest.substr(space + 1);
  const std::size_t tag = frame_text.find(' ');
  if (tag != std::string_view::npos) {
    const std::string_view t = frame_text.substr(tag + 1);
    if (t != "R" && t != "T") return fail(error, "unexpected text after the frame");
    frame_text = frame_text.substr(0, tag);
  }
  return parse_frame_text(frame_text, record.frame, error);
}

}  // namespace swimbench::drivers
