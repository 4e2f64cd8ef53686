#pragma once
// A control loop under the kernel's real-time scheduler: on a loaded machine (browsers on the
// operator page, the tracker, a compiler) a normal process's wake-ups come late by milliseconds;
// a SCHED_FIFO one is woken ahead of every normal process, and with its memory locked it takes no
// page fault in a tick.
#include <string>

namespace swimbench::bench::node {

// This process (its calling thread and any it starts later) under SCHED_FIFO at `priority`
// (1..99), its pages locked. "" when done, else why not (what was done stays done: a process
// that is real-time but could not lock its memory says so and runs on).
struct RealtimeResult {
  bool scheduled = false;
  std::string problem;
};
RealtimeResult enter_realtime(int priority);

}  // namespace swimbench::bench::node
