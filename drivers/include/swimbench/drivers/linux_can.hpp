#pragma once
// One-to-one mapping between CanFrame and the kernel's struct can_frame / struct canfd_frame.
#include <linux/can.h>

#include "swimbench/drivers/can_frame.hpp"

namespace swimbench::drivers {

static_assert(kCanEffFlag == CAN_EFF_FLAG && kCanRtrFlag == CAN_RTR_FLAG &&
              kCanErrFlag == CAN_ERR_FLAG && kCanFdBrs == CANFD_BRS && kCanFdEsi == CANFD_ESI &&
              kCanFdFdf == CANFD_FDF);

void to_linux(const CanFrame& in, can_frame& out);
void to_linux(const CanFrame& in, canfd_frame& out);
CanFrame from_linux(const can_frame& in);
CanFrame from_linux(const canfd_frame& in);

}  // namespace swimbench::drivers
