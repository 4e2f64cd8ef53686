#pragma once
// One CAN or CAN FD frame, laid out as the kernel's `struct can_frame` / `struct canfd_frame`
// describe it: a 32-bit identifier word carrying the EFF/RTR/ERR flags, a length in bytes, the FD
// flags and up to 64 data bytes. Keeping the kernel's meaning of every field makes the SocketCAN,
// cannelloni and candump mappings one-to-one and lets the robot-side code use it without an OS.
#include <array>
#include <cstdint>

namespace swimbench::drivers {

inline constexpr std::uint32_t kCanEffFlag = 0x80000000U;  // 29-bit identifier
inline constexpr std::uint32_t kCanRtrFlag = 0x40000000U;  // remote transmission request
inline constexpr std::uint32_t kCanErrFlag = 0x20000000U;  // error message frame
inline constexpr std::uint32_t kCanSffMask = 0x000007FFU;
inline constexpr std::uint32_t kCanEffMask = 0x1FFFFFFFU;
inline constexpr std::uint8_t kCanFdBrs = 0x01;  // bit rate switch
inline constexpr std::uint8_t kCanFdEsi = 0x02;  // error state indicator
// Set by Linux >= 5.14 on every received CAN FD frame (CANFD_FDF); harmless when sent.
inline constexpr std::uint8_t kCanFdFdf = 0x04;
inline constexpr std::uint8_t kCanFdKnownFlags = kCanFdBrs | kCanFdEsi | kCanFdFdf;
inline constexpr std::uint8_t kCanMaxLen = 8;
inline constexpr std::uint8_t kCanFdMaxLen = 64;

struct CanFrame {
  std::uint32_t id = 0;    // identifier plus kCan*Flag bits, as can_frame::can_id
  std::uint8_t len = 0;    // payload length in bytes (for RTR: the requested DLC)
  std::uint8_t flags = 0;  // CAN FD flags (BRS, ESI); zero for classic frames
  bool fd = false;         // a CAN FD frame (canfd_frame), else classic CAN 2.0
  std::array<std::uint8_t, kCanFdMaxLen> data{};

  constexpr bool extended() const { return (id & kCanEffFlag) != 0; }
  constexpr bool remote() const { return (id & kCanRtrFlag) != 0; }
  constexpr bool error() const { return (id & kCanErrFlag) != 0; }
  // The identifier without flags (11 or 29 bits; for error frames the error class bits).
  constexpr std::uint32_t arbitration_id() const {
    return extended() || error() ? (id & kCanEffMask) : (id & kCanSffMask);
  }
};

bool operator==(const CanFrame& a, const CanFrame& b);

// Valid CAN FD payload lengths are 0..8, 12, 16, 20, 24, 32, 48, 64.
bool valid_fd_length(unsigned len);
// The smallest valid CAN FD length that holds `len` bytes (len <= 64).
std::uint8_t fd_length_for(unsigned len);
// Whether the frame is well formed: identifier fits its format, length valid for its kind.
bool well_formed(const CanFrame& frame);

}  // namespace swimbench::drivers
