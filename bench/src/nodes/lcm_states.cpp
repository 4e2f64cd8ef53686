#include "lcm_states.hpp"

#include <swimbench_lcm/actuator_status_t.hpp>
#include <swimbench_lcm/plant_truth_t.hpp>

namespace swimbench::bench {
namespace {

namespace drv = swimbench::drivers;
using Status = swimbench_lcm::actuator_status_t;
using Truth = swimbench_lcm::plant_truth_t;

// The plant's truth carries the same NMT and vent values as the actuate node's status.
static_assert(Truth::CONTROLLER_STATE_BOOT == Status::NODE_STATE_BOOT &&
                  Truth::CONTROLLER_STATE_STOPPED == Status::NODE_STATE_STOPPED &&
                  Truth::CONTROLLER_STATE_OPERATIONAL == Status::NODE_STATE_OPERATIONAL &&
                  Truth::CONTROLLER_STATE_PRE_OPERATIONAL == Status::NODE_STATE_PRE_OPERATIONAL,
              "PLANT_TRUTH and ACTUATOR_STATUS name the NMT states alike");
static_assert(Truth::VENT_REASON_SENSOR_FAULT == Status::VENT_REASON_SENSOR_FAULT &&
                  Truth::VENT_REASON_ESTOP == Status::VENT_REASON_ESTOP,
              "PLANT_TRUTH and ACTUATOR_STATUS name the vent reasons alike");

constexpr drv::ClientState kClientStates[] = {
    drv::ClientState::kWaitingForNode, drv::ClientState::kEnabling, drv::ClientState::kStreaming,
    drv::ClientState::kDisabled,       drv::ClientState::kFault,    drv::ClientState::kEstopped};
static_assert(Status::CLIENT_STATE_WAITING_FOR_NODE == 0 && Status::CLIENT_STATE_ENABLING == 1 &&
                  Status::CLIENT_STATE_STREAMING == 2 && Status::CLIENT_STATE_DISABLED == 3 &&
                  Status::CLIENT_STATE_FAULT == 4 && Status::CLIENT_STATE_ESTOPPED == 5,
              "kClientStates lists the client states in the order of their constants");

constexpr drv::FaultCause kFaults[] = {drv::FaultCause::kNone, drv::FaultCause::kBusOff,
                                       drv::FaultCause::kErrorPassive, drv::FaultCause::kNodeFault,
                                       drv::FaultCause::kNodeLost};
static_assert(Status::FAULT_NONE == 0 && Status::FAULT_BUS_OFF == 1 &&
                  Status::FAULT_ERROR_PASSIVE == 2 && Status::FAULT_NODE_FAULT == 3 &&
                  Status::FAULT_NODE_LOST == 4,
              "kFaults lists the fault causes in the order of their constants");

template <typename E, std::size_t N>
std::int8_t index_of(const E (&table)[N], E value) {
  for (std::size_t i = 0; i < N; ++i)
    if (table[i] == value) return static_cast<std::int8_t>(i);
  return -1;
}

std::string unknown(std::int8_t value) {
  return "unknown (" + std::to_string(value) + ")";
}

// The name of the constant at `value` in a closed set's table; a value outside it, as a number.
template <class E, std::size_t N>
std::string name_at(const E (&table)[N], std::int8_t value) {
  if (value < 0 || static_cast<std::size_t>(value) >= N) return unknown(value);
  return drv::describe(table[value]);
}

}  // namespace

std::int8_t lcm_client_state(drv::ClientState state) {
  return index_of(kClientStates, state);
}

std::int8_t lcm_fault(drv::FaultCause cause) {
  return index_of(kFaults, cause);
}

std::int8_t lcm_node_state(drv::NodeState state) {
  return static_cast<std::int8_t>(static_cast<std::uint8_t>(state));
}

std::int8_t lcm_vent_reason(drv::VentReason reason) {
  return static_cast<std::int8_t>(static_cast<std::uint8_t>(reason));
}

std::string client_state_name(std::int8_t value) {
  return name_at(kClientStates, value);
}

std::string fault_name(std::int8_t value) {
  return name_at(kFaults, value);
}

std::string node_state_name(std::int8_t value) {
  const auto state = static_cast<drv::NodeState>(static_cast<std::uint8_t>(value));
  switch (state) {
    case drv::NodeState::kBoot:
    case drv::NodeState::kStopped:
    case drv::NodeState::kOperational:
    case drv::NodeState::kPreOperational:
      return drv::describe(state);
  }
  return unknown(value);
}

std::string vent_reason_name(std::int8_t value) {
  const auto reason = static_cast<drv::VentReason>(static_cast<std::uint8_t>(value));
  const std::string name = drv::describe(reason);
  return name == "unknown" ? unknown(value) : name;
}

}  // namespace swimbench::bench
