// Raw SocketCAN: bound to one interface, kernel filters, error frames enabled, kernel receive
// timestamps, non-blocking with poll. ENOBUFS (the interface's transmit queue is full) drops the
// frame and is counted; it never blocks the control loop.
#include <fcntl.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "swimbench/drivers/linux_can.hpp"
#include "transports.hpp"

namespace swimbench::drivers {
namespace {

class SocketCanTransport final : public CanTransport {
 public:
  explicit SocketCanTransport(const std::string& interface) : interface_(interface) {
    if (interface.empty() || interface.size() >= IFNAMSIZ) {
      throw TransportError("socketcan: interface name '" + interface + "' is empty or too long");
    }
    fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
    if (fd_ < 0) {
      throw TransportError("socketcan:" + interface + ": socket(PF_CAN): " + std::strerror(errno) +
                           " (does this kernel have CAN support?)");
    }
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
    if (::ioctl(fd_, SIOCGIFINDEX, &ifr) != 0) fail("no such interface");
    const int index = ifr.ifr_ifindex;
    if (::ioctl(fd_, SIOCGIFMTU, &ifr) == 0) fd_capable_ = ifr.ifr_mtu == CANFD_MTU;
    const int on = 1;
    if (fd_capable_ && ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
      fail("CAN_RAW_FD_FRAMES");
    }
    const can_err_mask_t errors = CAN_ERR_MASK;
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) != 0) {
      fail("CAN_RAW_ERR_FILTER");
    }
    if (::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on) != 0) fail("SO_TIMESTAMP");
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = index;
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) fail("bind");
  }
  ~SocketCanTransport() override { ::close(fd_); }

  bool receive(std::vector<ReceivedFrame>& out, int timeout_ms) override {
    const int ready = wait_readable(fd_, timeout_ms);
    if (ready <= 0) return ready == 0;
    for (;;) {
      canfd_frame raw{};
      std::uint64_t stamp = 0;
      const ssize_t n = receive_stamped(fd_, &raw, sizeof raw, stamp);
      if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return true;
        last_error_ = std::strerror(errno);
        return errno == ENETDOWN;  // interface down: keep going, it may come back
      }
      ReceivedFrame rf;
      if (n == static_cast<ssize_t>(CAN_MTU)) {
        can_frame classic{};
        std::memcpy(&classic, &raw, sizeof classic);
        rf.frame = from_linux(classic);
      } else if (n == static_cast<ssize_t>(CANFD_MTU)) {
        rf.frame = from_linux(raw);
      } else {
        ++counters_.rejected;
        last_error_ = "short read from the CAN socket";
        continue;
      }
      rf.timestamp_us = stamp;
      out.push_back(rf);
      ++counters_.received;
    }
  }

  void set_filters(const std::vector<CanFilter>& filters) override {
    std::vector<can_filter> k;
    for (const CanFilter& f : filters) k.push_back({f.id, f.mask});
    // An empty list means: receive everything (the kernel's default filter).
    if (k.empty()) k.push_back({0, 0});
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, k.data(),
                     static_cast<socklen_t>(k.size() * sizeof(can_filter))) != 0) {
      throw TransportError("socketcan:" + interface_ + ": CAN_RAW_FILTER: " + std::strerror(errno));
    }
  }
  int fd() const override { return fd_; }
  std::string interface_name() const override { return interface_; }

 protected:
  SendStatus do_send(const CanFrame& frame) override {
    if (!well_formed(frame)) {
      last_error_ = "malformed frame not sent";
      return SendStatus::kError;
    }
    ssize_t n = 0;
    std::size_t want = 0;
    if (frame.fd) {
      if (!fd_capable_) {
        last_error_ = interface_ + " is not a CAN FD interface (MTU 16)";
        return SendStatus::kError;
      }
      canfd_frame k{};
      to_linux(frame, k);
      want = CANFD_MTU;
      n = ::write(fd_, &k, want);
    } else {
      can_frame k{};
      to_linux(frame, k);
      want = CAN_MTU;
      n = ::write(fd_, &k, want);
    }
    if (n == static_cast<ssize_t>(want)) return SendStatus::kSent;
    last_error_ = std::strerror(errno);
    if (errno == ENOBUFS || errno == EAGAIN || errno == EWOULDBLOCK) return SendStatus::kQueueFull;
    return SendStatus::kError;
  }

 private:
  [[noreturn]] void fail(const char* what) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw TransportError("socketcan:" + interface_ + ": " + what + ": " + why);
  }

  std::string interface_;
  int fd_ = -1;
  bool fd_capable_ = false;
};

}  // namespace

std::unique_ptr<CanTransport> open_socketcan(const std::string& interface) {
  return std::make_unique<SocketCanTransport>(interface);
}

}  // namespace swimbench::drivers
