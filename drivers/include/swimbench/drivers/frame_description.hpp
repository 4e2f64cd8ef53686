#pragma once
// What a frame means in the actuator protocol, in words, for `swimbench can dump --decode`.
#include <string>

#include "swimbench/drivers/actuator_protocol.hpp"

namespace swimbench::drivers {

std::string describe_frame(const ActuatorProtocol& protocol, const CanFrame& frame);

}  // namespace swimbench::drivers
