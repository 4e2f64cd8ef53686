#pragma once
// Host client and robot-side controller joined by an in-memory bus with simulated time, for
// frame-level tests of the protocol logic (the transports are tested on their own).
#include <functional>
#include <vector>

#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/drivers/node_controller.hpp"

namespace swimbench::drivers::test {

class RecordingSink : public FrameSink {
 public:
  bool send(const CanFrame& frame) override {
    if (!accept) {
      ++refused;
      return false;
    }
    frames.push_back(frame);
    return true;
  }
  std::vector<CanFrame> frames;
  bool accept = true;
  int refused = 0;
};

struct SimBus {
  SimBus(const ActuatorClientConfig& c, const NodeControllerConfig& n) : client(c), node(n) {}

  // Runs both sides for `us` microseconds in 100 us steps. The bus carries frames only while
  // `bus_up`; `node_alive` false stops the node (a dead board).
  void run(std::uint64_t us) {
    const std::uint64_t end = now + us;
    while (now < end) {
      now += 100;
      RecordingSink out;
      out.accept = bus_up;
      client.tick(now, out);
      for (const CanFrame& f : out.frames) {
        host_sent.push_back({now, f});
        if (node_alive) node.on_frame(f, now);
      }
      if (!node_alive) continue;
      node.tick(now);
      CanFrame f;
      while (node.pop_outbox(f)) {
        if (bus_up) client.on_frame(f, now);
      }
      if (observe) observe();
    }
  }

  ActuatorClient client;
  NodeController node;
  std::uint64_t now = 1000;
  bool bus_up = true;
  bool node_alive = true;
  std::vector<std::pair<std::uint64_t, CanFrame>> host_sent;
  std::function<void()> observe;
};

}  // namespace swimbench::drivers::test
