#pragma once
// The two ends of the bus run as loops over a transport: the host's ActuatorClient at its control
// rate, and the robot-side NodeController (the plant's, or a board's test harness). Each waits on
// the transport's descriptor until its next deadline (ppoll, microsecond resolution), so frames
// are handled as they arrive and ticks start on time. Tick lateness is recorded for the jitter
// benchmark.
#include <atomic>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/drivers/can_transport.hpp"
#include "swimbench/drivers/node_controller.hpp"

namespace swimbench::drivers {

// Writes every frame seen or sent in candump -l syntax.
class CandumpWriter {
 public:
  CandumpWriter(std::ostream& out, std::string interface) : out_(out), interface_(interface) {}
  void write(const CanFrame& frame, std::uint64_t timestamp_us);

 private:
  std::ostream& out_;
  std::string interface_;
};

// Tick lateness in constant memory, so that a node running for days does not grow: exact below
// 1024 us, within 1/64 (1.6 %) of the value above, the maximum exact.
class LatenessStats {
 public:
  LatenessStats();
  // One tick `late_us` after its schedule (capped at UINT32_MAX).
  void record(std::uint64_t late_us);
  std::uint64_t ticks() const { return ticks_; }
  // Percentile (0..100) of the recorded lateness, microseconds (the lower edge of its bin).
  double percentile(double p) const;
  std::uint32_t max() const { return max_; }
  // "N ticks, p50 A us, p99 B us, max C us".
  std::string summary() const;

 private:
  std::vector<std::uint64_t> bins_;  // counts per bin (control_loops.cpp)
  std::uint64_t ticks_ = 0;
  std::uint32_t max_ = 0;
};

class ActuatorLoop {
 public:
  ActuatorLoop(ActuatorClient& client, CanTransport& transport)
      : client_(client), transport_(transport) {}
  // Runs until `stop` is set or `duration_us` has passed (0: until stop).
  void run(const std::atomic<bool>& stop, std::uint64_t duration_us);
  // Called before each control tick with the current monotonic time: set targets here.
  std::function<void(std::uint64_t now_us)> before_tick;
  CandumpWriter* log = nullptr;
  bool record_lateness = false;
  const LatenessStats& lateness() const { return lateness_; }

 private:
  ActuatorClient& client_;
  CanTransport& transport_;
  LatenessStats lateness_;
};

class NodeLoop {
 public:
  NodeLoop(NodeController& node, CanTransport& transport) : node_(node), transport_(transport) {}
  void run(const std::atomic<bool>& stop, std::uint64_t duration_us);
  // Called after every frame the node handled (for a test that checks what it applied).
  std::function<void(const CanFrame& frame, std::uint64_t now_us)> after_frame;
  // Called each tick (1 kHz) before the controller's own tick: actuator models update here.
  std::function<void(std::uint64_t now_us)> before_tick;
  std::uint32_t tick_us = 1000;
  CandumpWriter* log = nullptr;

 private:
  NodeController& node_;
  CanTransport& transport_;
};

}  // namespace swimbench::drivers
