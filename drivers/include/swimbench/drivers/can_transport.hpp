#pragma once
// A CAN bus endpoint chosen by URL:
//   socketcan:IFACE              raw SocketCAN socket on a kernel CAN interface (can0, vcan0)
//   udp:HOST:PORT@LOCALPORT      cannelloni v2 datagrams to HOST:PORT, received on LOCALPORT
// Sends never block: a full transmit queue is reported (and counted) so the control loop drops
// that frame and sends fresher values on its next tick.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/drivers/can_frame.hpp"

namespace swimbench::drivers {

class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReceivedFrame {
  CanFrame frame;
  std::uint64_t timestamp_us = 0;  // receive time, microseconds since the epoch (kernel's if any)
};

enum class SendStatus { kSent, kQueueFull, kError };

struct TransportCounters {
  std::uint64_t sent = 0;
  std::uint64_t queue_full = 0;   // ENOBUFS / EAGAIN: dropped
  std::uint64_t send_errors = 0;  // anything else (interface down, frame too long for MTU, ...)
  std::uint64_t received = 0;
  std::uint64_t rejected = 0;       // malformed input (bad datagram, short read), counted not used
  std::uint64_t sequence_gaps = 0;  // UDP: datagrams missing by sequence number
};

// A filter as the kernel's struct can_filter: received when (id & mask) == (filter.id & mask).
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
};
// The identifiers one node's host side listens to: status, EMCY, the node heartbeat.
std::vector<CanFilter> node_filters(std::uint8_t node_id);

class CanTransport : public FrameSink {
 public:
  SendStatus send_frame(const CanFrame& frame);
  bool send(const CanFrame& frame) override { return send_frame(frame) == SendStatus::kSent; }
  // Waits up to timeout_ms (0: do not wait) and appends what arrived. False on a fatal error.
  virtual bool receive(std::vector<ReceivedFrame>& out, int timeout_ms) = 0;
  // Only these identifiers are received (error frames are always received when enabled).
  virtual void set_filters(const std::vector<CanFilter>& filters) = 0;
  virtual int fd() const = 0;
  // The interface name written in candump logs (can0, vcan0, udp).
  virtual std::string interface_name() const = 0;
  const TransportCounters& counters() const { return counters_; }
  const std::string& last_error() const { return last_error_; }

 protected:
  virtual SendStatus do_send(const CanFrame& frame) = 0;
  TransportCounters counters_;
  std::string last_error_;
};

// Opens the transport a URL names; throws TransportError with the reason if it cannot.
std::unique_ptr<CanTransport> open_transport(const std::string& url);

std::uint64_t realtime_now_us();
std::uint64_t monotonic_now_us();

}  // namespace swimbench::drivers
