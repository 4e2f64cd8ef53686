#pragma once
// The concrete transports behind open_transport().
#include <sys/types.h>

#include <cstddef>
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
// recv() on a socket with SO_TIMESTAMP that also returns the kernel's receive time
// (microseconds since the epoch), or now if the kernel gave none.
ssize_t receive_stamped(int fd, void* buffer, std::size_t size, std::uint64_t& time_us);
// Whether a frame passes a filter list the way the kernel's CAN_RAW_FILTER decides it.
bool passes_filters(const std::vector<CanFilter>& filters, const CanFrame& frame);

}  // namespace swimbench::drivers
