// The drivers' closed sets against the LCM types' constants: each state travels as the constant
// that names it and reads back as the driver's own word; a number no constant names is said so.
#include <gtest/gtest.h>

#include <set>
#include <swimbench_lcm/actuator_status_t.hpp>
#include <swimbench_lcm/plant_truth_t.hpp>

#include "../../bench/src/nodes/lcm_states.hpp"

namespace swimbench::bench {
namespace {

namespace drv = swimbench::drivers;
using Status = swimbench_lcm::actuator_status_t;
using Truth = swimbench_lcm::plant_truth_t;

TEST(LcmStates, EachClientStateTravelsAsTheConstantThatNamesIt) {
  const std::pair<drv::ClientState, std::int8_t> pairs[] = {
      {drv::ClientState::kWaitingForNode, Status::CLIENT_STATE_WAITING_FOR_NODE},
      {drv::ClientState::kEnabling, Status::CLIENT_STATE_ENABLING},
      {drv::ClientState::kStreaming, Status::CLIENT_STATE_STREAMING},
      {drv::ClientState::kDisabled, Status::CLIENT_STATE_DISABLED},
      {drv::ClientState::kFault, Status::CLIENT_STATE_FAULT},
      {drv::ClientState::kEstopped, Status::CLIENT_STATE_ESTOPPED}};
  std::set<std::int8_t> seen;
  for (const auto& [state, constant] : pairs) {
    EXPECT_EQ(lcm_client_state(state), constant) << drv::describe(state);
    EXPECT_EQ(client_state_name(constant), drv::describe(state));
    seen.insert(constant);
  }
  EXPECT_EQ(seen.size(), std::size(pairs));
  EXPECT_EQ(client_state_name(2), "streaming");
  EXPECT_EQ(client_state_name(6), "unknown (6)");
  EXPECT_EQ(client_state_name(-1), "unknown (-1)");
}

TEST(LcmStates, EachFaultCauseTravelsAsTheConstantThatNamesIt) {
  const std::pair<drv::FaultCause, std::int8_t> pairs[] = {
      {drv::FaultCause::kNone, Status::FAULT_NONE},
      {drv::FaultCause::kBusOff, Status::FAULT_BUS_OFF},
      {drv::FaultCause::kErrorPassive, Status::FAULT_ERROR_PASSIVE},
      {drv::FaultCause::kNodeFault, Status::FAULT_NODE_FAULT},
      {drv::FaultCause::kNodeLost, Status::FAULT_NODE_LOST}};
  for (const auto& [cause, constant] : pairs) {
    EXPECT_EQ(lcm_fault(cause), constant) << drv::describe(cause);
    EXPECT_EQ(fault_name(constant), drv::describe(cause));
  }
  EXPECT_EQ(fault_name(1), "bus-off");
  EXPECT_EQ(fault_name(5), "unknown (5)");
}

// The NMT states keep the values a CANopen heartbeat carries (CiA 301: 0x04 stopped, 0x05
// operational, 0x7F pre-operational), in ACTUATOR_STATUS and PLANT_TRUTH alike.
TEST(LcmStates, TheNmtStateIsTheHeartbeatsOwnByte) {
  EXPECT_EQ(lcm_node_state(drv::NodeState::kStopped), 0x04);
  EXPECT_EQ(lcm_node_state(drv::NodeState::kOperational), 0x05);
  EXPECT_EQ(lcm_node_state(drv::NodeState::kPreOperational), 0x7F);
  EXPECT_EQ(Status::NODE_STATE_OPERATIONAL, 0x05);
  EXPECT_EQ(Truth::CONTROLLER_STATE_PRE_OPERATIONAL, 0x7F);
  EXPECT_EQ(node_state_name(Truth::CONTROLLER_STATE_STOPPED), "stopped");
  EXPECT_EQ(node_state_name(Status::NODE_STATE_BOOT), "boot");
  EXPECT_EQ(node_state_name(3), "unknown (3)");
}

TEST(LcmStates, TheVentReasonIsTheControllersOwnByte) {
  EXPECT_EQ(lcm_vent_reason(drv::VentReason::kEstop), Status::VENT_REASON_ESTOP);
  EXPECT_EQ(lcm_vent_reason(drv::VentReason::kSensorFault), Truth::VENT_REASON_SENSOR_FAULT);
  EXPECT_EQ(vent_reason_name(Status::VENT_REASON_HOST_HEARTBEAT_LOST), "host heartbeat lost");
  EXPECT_EQ(vent_reason_name(Truth::VENT_REASON_NONE), "none");
  // A byte from a newer controller firmware, say: its number, not a name it does not have.
  EXPECT_EQ(lcm_vent_reason(static_cast<drv::VentReason>(9)), 9);
  EXPECT_EQ(vent_reason_name(9), "unknown (9)");
}

}  // namespace
}  // namespace swimbench::bench
