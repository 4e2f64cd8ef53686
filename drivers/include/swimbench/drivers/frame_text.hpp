#pragma once
// Text forms of frames that can-utils users already read and write:
//   cansend syntax      123#DEADBEEF   12345678#00.11   123#R   123#R5   123##1DEAD
//   candump -l lines    (1436509052.249713) can0 123#DEADBEEF
// Error frames print with their 8-digit identifier including the error flag (20000004#...).
#include <cstdint>
#include <string>
#include <string_view>

#include "swimbench/drivers/can_frame.hpp"

namespace swimbench::drivers {

// Frame in cansend / candump syntax (upper-case hex, as can-utils prints it).
std::string format_frame_text(const CanFrame& frame);
// Parses cansend syntax. On failure returns false and says what is wrong in `error`.
bool parse_frame_text(std::string_view text, CanFrame& frame, std::string& error);

struct CandumpRecord {
  std::int64_t seconds = 0;        // receive time, seconds since the epoch
  std::uint32_t microseconds = 0;  // 0..999999
  std::string interface;           // can0, vcan0, udp, ...
  CanFrame frame;
};

// One `candump -l` line, without the newline.
std::string format_candump_line(const CandumpRecord& record);
// Parses one `candump -l` line (an optional trailing R/T direction tag is accepted).
bool parse_candump_line(std::string_view line, CandumpRecord& record, std::string& error);

}  // namespace swimbench::drivers
