#pragma once
// The concrete transports behind open_transport().
#include <sys/socket.h>

#include <cstdint>
#include <memory>
#include <string>

#include "swimbench/drivers/can_transport.hpp"

namespace swimbench::drivers {

std::unique_ptr<CanTransport> open_socketcan(const std::string& interface);
// "HOST:PORT@LOCALPORT"
std::unique_ptr<CanTransport> open_udp(const std::string& spec);
// Waits for the descriptor to be readable: 1 ready, 0 timed out (or interrupted), -1 error.
int wait_readable(int fd, int timeout_ms);
// The kernel's receive time of a message read with recvmsg from a socket with SO_TIMESTAMP
// (microseconds since the epoch), or now if the kernel gave none.
std::uint64_t receive_time_us(msghdr& msg);
// Whether a frame passes a filter list the way the kernel's CAN_RAW_FILTER decides it.
bool passes_filters(const std::vector<CanFilter>& filters, const CanFrame& frame);

}  // namespace swimbench::drivers
