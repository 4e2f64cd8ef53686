#include "swimbench/drivers/can_frame.hpp"

#include <algorithm>

namespace swimbench::drivers {

bool operator==(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.len != b.len || a.flags != b.flags || a.fd != b.fd) return false;
  // An RTR frame carries no data; its len is only the requested DLC.
  if (a.remote()) return true;
  const unsigned n = std::min<unsigned>(a.len, kCanFdMaxLen);
  return std::equal(a.data.begin(), a.data.begin() + n, b.data.begin());
}

bool valid_fd_length(unsigned len) {
  return len <= 8 || len == 12 || len == 16 || len == 20 || len == 24 || len == 32 || len == 48 ||
         len == 64;
}

std::uint8_t fd_length_for(unsigned len) {
  constexpr unsigned kSizes[] = {12, 16, 20, 24, 32, 48, 64};
  if (len <= 8) return static_cast<std::uint8_t>(len);
  for (unsigned s : kSizes) {
    if (len <= s) return static_cast<std::uint8_t>(s);
  }
  return kCanFdMaxLen;
}

bool well_formed(const CanFrame& frame) {
  if (!frame.extended() && !frame.error() && (frame.id & kCanEffMask & ~kCanSffMask) != 0) {
    return false;
  }
  if (frame.fd) {
    if (frame.remote()) return false;  // CAN FD has no remote frames
    return valid_fd_length(frame.len) && (frame.flags & ~kCanFdKnownFlags) == 0;
  }
  return frame.len <= kCanMaxLen && frame.flags == 0;
}

}  // namespace swimbench::drivers
