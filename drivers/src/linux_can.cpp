#include "swimbench/drivers/linux_can.hpp"

#include <cstring>

namespace swimbench::drivers {

void to_linux(const CanFrame& in, can_frame& out) {
  std::memset(&out, 0, sizeof out);
  out.can_id = in.id;
  out.len = in.len > CAN_MAX_DLEN ? CAN_MAX_DLEN : in.len;
  if (!in.remote()) std::memcpy(out.data, in.data.data(), out.len);
}

void to_linux(const CanFrame& in, canfd_frame& out) {
  std::memset(&out, 0, sizeof out);
  out.can_id = in.id;
  out.len = in.len > CANFD_MAX_DLEN ? CANFD_MAX_DLEN : in.len;
  out.flags = in.flags;
  std::memcpy(out.data, in.data.data(), out.len);
}

CanFrame from_linux(const can_frame& in) {
  CanFrame f;
  f.id = in.can_id;
  f.len = in.len > CAN_MAX_DLEN ? CAN_MAX_DLEN : in.len;
  if (!f.remote()) std::memcpy(f.data.data(), in.data, f.len);
  return f;
}

CanFrame from_linux(const canfd_frame& in) {
  CanFrame f;
  f.id = in.can_id;
  f.fd = true;
  f.len = in.len > CANFD_MAX_DLEN ? CANFD_MAX_DLEN : in.len;
  f.flags = in.flags;
  std::memcpy(f.data.data(), in.data, f.len);
  return f;
}

}  // namespace swimbench::drivers
