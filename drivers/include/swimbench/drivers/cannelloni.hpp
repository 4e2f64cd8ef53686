#pragma once
// The cannelloni version 2 UDP data format, byte for byte, so that a cannelloni peer can bridge
// our traffic onto a real bus:
//   header  version (=2) | op code (DATA=0) | sequence number | frame count (16-bit big-endian)
//   frame   can_id (32-bit big-endian, with EFF/RTR/ERR flags) | length (0x80 set for CAN FD)
//           | FD flags (CAN FD only) | data (none for RTR frames)
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "swimbench/drivers/can_frame.hpp"

namespace swimbench::drivers {

inline constexpr std::uint8_t kCannelloniVersion = 2;
inline constexpr std::uint8_t kCannelloniOpData = 0;
inline constexpr std::size_t kCannelloniHeaderSize = 5;
inline constexpr std::uint8_t kCannelloniFdBit = 0x80;
// Keeps a datagram inside one Ethernet MTU, as cannelloni does by default.
inline constexpr std::size_t kCannelloniMaxDatagram = 1472;

// Bytes one frame takes on the wire.
std::size_t cannelloni_frame_size(const CanFrame& frame);
// Appends a whole datagram to `out` (cleared first).
void encode_cannelloni(std::span<const CanFrame> frames, std::uint8_t sequence,
                       std::vector<std::uint8_t>& out);

enum class CannelloniError {
  kNone,
  kTooShort,   // shorter than the header
  kVersion,    // version byte is not 2
  kOpCode,     // not a DATA datagram
  kTruncated,  // the frame count promises more bytes than there are
  kBadLength,  // classic length > 8 or FD length not a valid FD size
  kTrailing,   // bytes left after the promised frames
};
const char* describe(CannelloniError error);

struct CannelloniDatagram {
  std::uint8_t sequence = 0;
  std::vector<CanFrame> frames;
};

// Decodes a datagram. On error, `datagram.frames` keeps the frames decoded before the fault so a
// caller can count them, but a caller that wants all-or-nothing checks the error first.
CannelloniError decode_cannelloni(std::span<const std::uint8_t> bytes,
                                  CannelloniDatagram& datagram);

}  // namespace swimbench::drivers
