// The UDP transport on loopback against a plain UDP socket peer: what it sends is byte-exact
// cannelloni v2, what a peer sends (several frames per datagram, as cannelloni batches) arrives
// intact, and malformed datagrams are counted and dropped without losing the good ones.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "swimbench/drivers/can_transport.hpp"
#include "swimbench/drivers/frame_text.hpp"

namespace swimbench::drivers {
namespace {

class Peer {
 public:
  explicit Peer(int port) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0) << std::strerror(errno);
    timeval tv{2, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~Peer() { ::close(fd_); }
  std::vector<std::uint8_t> receive() {
    std::vector<std::uint8_t> b(2048);
    const ssize_t n = ::recv(fd_, b.data(), b.size(), 0);
    b.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return b;
  }
  void send_to(int port, const std::vector<std::uint8_t>& bytes) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  }

 private:
  int fd_ = -1;
};

int base_port() {
  return 30000 + static_cast<int>(::getpid() % 10000) * 2;
}

CanFrame frame(const char* text) {
  CanFrame f;
  std::string e;
  EXPECT_TRUE(parse_frame_text(text, f, e)) << e;
  return f;
}

TEST(UdpTransport, SendsByteExactCannelloniDatagrams) {
  const int ours = base_port(), theirs = ours + 1;
  Peer peer(theirs);
  auto t = open_transport("udp:127.0.0.1:" + std::to_string(theirs) + "@" + std::to_string(ours));
  ASSERT_EQ(t->send_frame(frame("123#DEADBEEF")), SendStatus::kSent);
  ASSERT_EQ(t->send_frame(frame("301##1AABB")), SendStatus::kSent);
  EXPECT_EQ(peer.receive(),
            (std::vector<std::uint8_t>{2, 0, 0, 0, 1, 0, 0, 1, 0x23, 4, 0xDE, 0xAD, 0xBE, 0xEF}));
  EXPECT_EQ(peer.receive(),
            (std::vector<std::uint8_t>{2, 0, 1, 0, 1, 0, 0, 3, 0x01, 0x82, 0x01, 0xAA, 0xBB}));
  EXPECT_EQ(t->counters().sent, 2U);
}

TEST(UdpTransport, ReceivesBatchesCountsMalformedAndAppliesFilters) {
  const int ours = base_port() + 100, theirs = ours + 1;
  Peer peer(theirs);
  auto t = open_transport("udp:127.0.0.1:" + std::to_string(theirs) + "@" + std::to_string(ours));
  t->set_filters(node_filters(1));
  // Two frames in one datagram: node 1 status (passes) and node 2 heartbeat (filtered out).
  peer.send_to(ours, {2, 0, 7, 0, 2, 0, 0, 0x01, 0x81, 8,    1, 2,
                      3, 4, 5, 6, 7, 8, 0, 0,    0x07, 0x02, 1, 0x05});
  peer.send_to(ours, {2, 0, 8, 0, 3, 0, 0, 0x07, 0x01, 2});         // truncated: promises 3 frames
  peer.send_to(ours, {9, 9, 9});                                    // not cannelloni at all
  peer.send_to(ours, {2, 0, 10, 0, 1, 0, 0, 0x07, 0x01, 1, 0x05});  // node 1 heartbeat
  std::vector<ReceivedFrame> rx;
  for (int i = 0; i < 20 && rx.size() < 2; ++i) ASSERT_TRUE(t->receive(rx, 50));
  ASSERT_EQ(rx.size(), 2U);
  EXPECT_EQ(format_frame_text(rx[0].frame), "181#0102030405060708");
  EXPECT_EQ(format_frame_text(rx[1].frame), "701#05");
  EXPECT_EQ(t->counters().rejected, 2U);
  EXPECT_EQ(t->counters().sequence_gaps, 2U);  // 7 -> 10 with 8 and 9 dropped as malformed
  EXPECT_GT(rx[0].timestamp_us, 1'600'000'000'000'000ULL);
}

TEST(UdpTransport, BadUrlsSayWhatIsWrong) {
  auto message = [](const std::string& url) {
    try {
      open_transport(url);
    } catch (const TransportError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("udp:127.0.0.1:20000").find("expected udp:HOST:PORT@LOCALPORT"),
            std::string::npos);
  EXPECT_NE(message("udp:127.0.0.1:99999@20001").find("port"), std::string::npos);
  EXPECT_NE(message("udp:not-a-host:20000@20001").find("not an IPv4 address"), std::string::npos);
  EXPECT_NE(message("tcp:whatever").find("unknown CAN transport URL"), std::string::npos);
  // This kernel (or any without CAN) must say so rather than crash.
  const std::string can = message("socketcan:swimbench-none0");
  EXPECT_NE(can.find("socketcan:swimbench-none0"), std::string::npos) << can;
}

}  // namespace
}  // namespace swimbench::drivers
