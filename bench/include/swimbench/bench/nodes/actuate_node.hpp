#pragma once
// The actuate node (actuate_node.cpp): gait plans and direct commands over LCM to the robot
// over CAN; and a gait file published as a GAIT_PLAN.
#include <cstdint>
#include <string>

namespace swimbench::bench {

struct ActuateOptions {
  std::string can, config, lcm_url;
  double seconds = 0;
  int realtime_priority = 0;  // SCHED_FIFO priority of the control loop; 0: the normal scheduler
};

struct PlanOptions {
  std::string file, lcm_url;
  double period = 1.0;
  int cycles = 0;
  std::int64_t id = 1;
};

int run_actuate(const ActuateOptions& o);
int run_plan(const PlanOptions& o);

}  // namespace swimbench::bench
