// CAN over UDP in the cannelloni v2 data format (one datagram per send; a received datagram may
// carry many frames, as cannelloni batches them).
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "swimbench/drivers/cannelloni.hpp"
#include "transports.hpp"

namespace swimbench::drivers {
namespace {

int parse_port(const std::string& text, const std::string& spec) {
  if (text.empty() || text.size() > 5 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    throw TransportError("udp:" + spec + ": port '" + text + "' is not a number 1..65535");
  }
  const int port = std::stoi(text);
  if (port < 1 || port > 65535) throw TransportError("udp:" + spec + ": port out of 1..65535");
  return port;
}

class UdpTransport final : public CanTransport {
 public:
  UdpTransport(const sockaddr_in& remote, int local_port) : remote_(remote) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw TransportError(std::string("udp: socket: ") + std::strerror(errno));
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_port = htons(static_cast<std::uint16_t>(local_port));
    // Listen where we send: loopback peers stay on loopback.
    local.sin_addr.s_addr =
        remote.sin_addr.s_addr == htonl(INADDR_LOOPBACK) ? htonl(INADDR_LOOPBACK) : INADDR_ANY;
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
      const std::string why = std::strerror(errno);
      ::close(fd_);
      throw TransportError("udp: bind to local port " + std::to_string(local_port) + ": " + why);
    }
    // The kernel's receive time, as on SocketCAN: what the frames' timestamps mean should not
    // depend on the transport, nor on when this process got round to reading them.
    const int on = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on);
  }
  ~UdpTransport() override { ::close(fd_); }

  bool receive(std::vector<ReceivedFrame>& out, int timeout_ms) override {
    const int ready = wait_readable(fd_, timeout_ms);
    if (ready <= 0) return ready == 0;
    for (;;) {
      std::uint64_t now = 0;
      const ssize_t n = receive_stamped(fd_, buffer_.data(), buffer_.size(), now);
      if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
      const CannelloniError e =
          decode_cannelloni({buffer_.data(), static_cast<std::size_t>(n)}, datagram_);
      if (e != CannelloniError::kNone) {
        ++counters_.rejected;
        last_error_ = describe(e);
        continue;
      }
      if (have_sequence_ && datagram_.sequence != static_cast<std::uint8_t>(last_sequence_ + 1)) {
        counters_.sequence_gaps +=
            static_cast<std::uint8_t>(datagram_.sequence - last_sequence_ - 1);
      }
      have_sequence_ = true;
      last_sequence_ = datagram_.sequence;
      for (const CanFrame& f : datagram_.frames) {
        if (!passes_filters(filters_, f)) continue;
        out.push_back({f, now});
        ++counters_.received;
      }
    }
  }

  void set_filters(const std::vector<CanFilter>& filters) override { filters_ = filters; }
  int fd() const override { return fd_; }
  std::string interface_name() const override { return "udp"; }

 protected:
  SendStatus do_send(const CanFrame& frame) override {
    if (!well_formed(frame)) {
      last_error_ = "malformed frame not sent";
      return SendStatus::kError;
    }
    encode_cannelloni({&frame, 1}, sequence_, wire_);
    const ssize_t n = ::sendto(fd_, wire_.data(), wire_.size(), 0,
                               reinterpret_cast<const sockaddr*>(&remote_), sizeof remote_);
    if (n == static_cast<ssize_t>(wire_.size())) {
      ++sequence_;
      return SendStatus::kSent;
    }
    last_error_ = std::strerror(errno);
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) return SendStatus::kQueueFull;
    // Nobody listening yet on loopback gives ECONNREFUSED on a later call; not a fault of ours.
    return errno == ECONNREFUSED ? SendStatus::kQueueFull : SendStatus::kError;
  }

 private:
  int fd_ = -1;
  sockaddr_in remote_;
  std::uint8_t sequence_ = 0;
  std::uint8_t last_sequence_ = 0;
  bool have_sequence_ = false;
  std::vector<CanFilter> filters_;
  std::vector<std::uint8_t> wire_;
  std::array<std::uint8_t, 65536> buffer_{};
  CannelloniDatagram datagram_;
};

}  // namespace

bool passes_filters(const std::vector<CanFilter>& filters, const CanFrame& frame) {
  if (filters.empty() || frame.error()) return true;
  for (const CanFilter& f : filters) {
    if ((frame.id & f.mask) == (f.id & f.mask)) return true;
  }
  return false;
}

std::unique_ptr<CanTransport> open_udp(const std::string& spec) {
  const std::size_t at = spec.find('@');
  const std::size_t colon = spec.rfind(':', at);
  if (at == std::string::npos || colon == std::string::npos) {
    throw TransportError("udp:" + spec + ": expected udp:HOST:PORT@LOCALPORT");
  }
  std::string host = spec.substr(0, colon);
  const int port = parse_port(spec.substr(colon + 1, at - colon - 1), spec);
  const int local_port = parse_port(spec.substr(at + 1), spec);
  if (host == "localhost") host = "127.0.0.1";
  sockaddr_in remote{};
  remote.sin_family = AF_INET;
  remote.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, host.c_str(), &remote.sin_addr) != 1) {
    throw TransportError("udp:" + spec + ": host '" + host + "' is not an IPv4 address");
  }
  return std::make_unique<UdpTransport>(remote, local_port);
}

}  // namespace swimbench::drivers
