#pragma once
// The drivers' closed sets as the LCM types' enumerated constants, and back to the drivers' own
// words for people (logs, the operator page, a trial's reason). The mapping is spelt out value by
// value, so that a reordered driver enum cannot change what a logged number means.
#include <cstdint>
#include <string>

#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/drivers/actuator_protocol.hpp"

namespace swimbench::bench {

std::int8_t lcm_client_state(drivers::ClientState state);
std::int8_t lcm_fault(drivers::FaultCause cause);
// The NMT state and the vent reason keep their wire values (an unknown one stays its number).
std::int8_t lcm_node_state(drivers::NodeState state);
std::int8_t lcm_vent_reason(drivers::VentReason reason);

// A value no constant names reads "unknown (N)": a newer or forged sender, never a guess.
std::string client_state_name(std::int8_t value);
std::string fault_name(std::int8_t value);
std::string node_state_name(std::int8_t value);
std::string vent_reason_name(std::int8_t value);

}  // namespace swimbench::bench
