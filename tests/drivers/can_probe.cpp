// can_probe: the programs the multi-process and kernel tests run (statically linked for the VM).
//   can_probe node URL SECONDS [fd]      robot-side controller; checks what it applied
//   can_probe host URL SECONDS RATE [fd] host client streaming a counting pattern
//   can_probe filters IFACE              kernel filters and receive timestamps
//   can_probe enobufs IFACE              a burst into a short transmit queue never blocks
//   can_probe errframes IFACE            error frames through the kernel to the client
//   can_probe traffic URL | dump URL N   fixed traffic, and our candump -l of it
// Output lines: "CHECK <name> PASS|FAIL|SKIP <detail>" and "key=value" summaries.
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "swimbench/drivers/bus_error.hpp"
#include "swimbench/drivers/control_loops.hpp"
#include "swimbench/drivers/frame_text.hpp"

using namespace swimbench::drivers;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop = true;
}

constexpr unsigned kChannels = 6;
constexpr int kPatternPeriod = 16000;

int check(const char* name, bool ok, const std::string& detail) {
  std::printf("CHECK %s %s %s\n", name, ok ? "PASS" : "FAIL", detail.c_str());
  std::fflush(stdout);
  return ok ? 0 : 1;
}

ProtocolConfig protocol(bool fd) {
  return {1, 127, static_cast<std::uint8_t>(fd ? 16 : kChannels), fd};
}

int run_node(const std::string& url, double seconds, bool fd) {
  auto transport = open_transport(url);
  NodeControllerConfig config;
  config.protocol = protocol(fd);
  NodeController node(config);
  NodeLoop loop(node, *transport);
  std::array<int, kMaxChannels> last_value{};
  std::array<int, kMaxChannels> last_counter{};
  std::array<bool, kMaxChannels> seen{};
  std::uint64_t order_errors = 0, last_host_frame = 0, vents_reported = 0;
  const ActuatorProtocol& p = node.protocol();
  std::uint32_t accepted_before = 0;
  loop.after_frame = [&](const CanFrame& f, std::uint64_t now) {
    const DecodedFrame d = p.decode(f);
    if (d.kind == FrameKind::kCommand || d.kind == FrameKind::kHostHeartbeat ||
        d.kind == FrameKind::kNmt) {
      last_host_frame = now;
    }
    if (node.counters().accepted != accepted_before) {
      accepted_before = node.counters().accepted;
      const unsigned slot = d.block.first_channel / kChannelsPerClassicFrame;
      const int value = d.block.raw[0] + kPatternPeriod / 2;
      const int modulus = fd ? 256 : 16;
      if (seen[slot]) {
        const int dv = (value - last_value[slot] + kPatternPeriod) % kPatternPeriod;
        const int dc = (d.block.counter - last_counter[slot] + modulus) % modulus;
        if (dv != dc) ++order_errors;
      }
      seen[slot] = true;
      last_value[slot] = value;
      last_counter[slot] = d.block.counter;
    }
    for (unsigned c = 0; c < config.protocol.channels; ++c)
      node.set_measured(c, node.setpoint_raw(c));
  };
  loop.before_tick = [&](std::uint64_t) {
    if (node.counters().vents != vents_reported) {
      vents_reported = node.counters().vents;
      std::printf("VENT reason=%s after_last_host_frame_us=%llu\n", describe(node.vent_reason()),
                  static_cast<unsigned long long>(node.vented_at_us() - last_host_frame));
      std::fflush(stdout);
    }
  };
  loop.run(g_stop, static_cast<std::uint64_t>(seconds * 1e6));
  const NodeCounters& c = node.counters();
  std::printf(
      "node accepted=%u lost=%u repeated=%u sequence=%u checksum=%u format=%u "
      "order_errors=%llu state=%d reason=%s\n",
      c.accepted, c.lost, c.rejected_repeated, c.rejected_sequence, c.rejected_checksum,
      c.rejected_format, static_cast<unsigned long long>(order_errors),
      static_cast<int>(node.state()), describe(node.vent_reason()));
  return 0;
}

int run_host(const std::string& url, double seconds, double rate, bool fd) {
  auto transport = open_transport(url);
  transport->set_filters(node_filters(1));
  ActuatorClientConfig config;
  config.protocol = protocol(fd);
  config.rate_hz = rate;
  config.envelope = ActuatorEnvelope(config.protocol.channels, {-1.0, 1.0, 3.0});
  ActuatorClient client(config);
  ActuatorLoop loop(client, *transport);
  loop.record_lateness = true;
  long k = 0;
  loop.before_tick = [&](std::uint64_t now) {
    if (client.state() == ClientState::kStreaming) ++k;
    const double v = from_raw(static_cast<std::int16_t>(k % kPatternPeriod - kPatternPeriod / 2));
    std::array<double, kMaxChannels> t{};
    t.fill(v);
    client.set_targets(t.data(), config.protocol.channels, now);
  };
  client.enable(monotonic_now_us());
  loop.run(g_stop, static_cast<std::uint64_t>(seconds * 1e6));
  const ClientCounters& c = client.counters();
  std::printf(
      "host ticks=%llu overruns=%llu command_frames=%llu tx_dropped=%llu status=%llu "
      "state=%s p50_us=%.0f p99_us=%.0f max_us=%u\n",
      static_cast<unsigned long long>(c.ticks), static_cast<unsigned long long>(c.tick_overruns),
      static_cast<unsigned long long>(c.command_frames_sent),
      static_cast<unsigned long long>(c.tx_dropped),
      static_cast<unsigned long long>(c.status_received), describe(client.state()),
      loop.lateness().percentile(50), loop.lateness().percentile(99), loop.lateness().max());
  return 0;
}

std::vector<ReceivedFrame> collect(CanTransport& t, int ms) {
  std::vector<ReceivedFrame> rx;
  const std::uint64_t end = monotonic_now_us() + static_cast<std::uint64_t>(ms) * 1000;
  while (monotonic_now_us() < end) t.receive(rx, 5);
  return rx;
}

int run_filters(const std::string& iface) {
  auto listener = open_transport("socketcan:" + iface);
  auto other = open_transport("socketcan:" + iface);
  auto sender = open_transport("socketcan:" + iface);
  listener->set_filters(node_filters(1));
  const ActuatorProtocol node1({1, 127, 6, false}), node2({2, 127, 6, false});
  const std::array<std::int16_t, kMaxChannels> raw{};
  const std::array<ChannelState, kMaxChannels> st{};
  const CanFrame wanted[] = {
      node1.encode_status(0, 1, raw, st),
      node1.encode_node_heartbeat(NodeState::kOperational, VentReason::kNone),
      node1.encode_emcy({})};
  const CanFrame unwanted[] = {
      node2.encode_status(0, 1, raw, st),
      node2.encode_node_heartbeat(NodeState::kOperational, VentReason::kNone),
      node1.encode_command(0, 0, raw)};
  const std::uint64_t before = realtime_now_us();
  for (const CanFrame& f : unwanted) sender->send(f);
  for (const CanFrame& f : wanted) sender->send(f);
  const std::uint64_t after = realtime_now_us();
  const auto got = collect(*listener, 200);
  const auto all = collect(*other, 50);
  int failures = 0;
  bool only_wanted = got.size() == 3;
  for (std::size_t i = 0; i < got.size() && i < 3; ++i)
    only_wanted = only_wanted && got[i].frame == wanted[i];
  failures +=
      check("kernel_filters", only_wanted && all.size() == 6,
            "filtered socket got " + std::to_string(got.size()) +
                " of 6 (want the 3 of node 1); unfiltered got " + std::to_string(all.size()));
  bool stamps = !got.empty();
  std::uint64_t worst = 0;
  for (const auto& r : got) {
    stamps = stamps && r.timestamp_us >= before && r.timestamp_us <= after + 1000;
    worst = std::max(worst, r.timestamp_us > before ? r.timestamp_us - before : 0);
  }
  failures += check("receive_timestamps", stamps,
                    "kernel stamps within the send window (+" + std::to_string(worst) + " us)");
  return failures;
}

int run_enobufs(const std::string& iface) {
  auto t = open_transport("socketcan:" + iface);
  CanFrame f;
  f.id = 0x123;
  f.len = 8;
  std::uint64_t worst_call = 0;
  int full = 0, sent = 0, errors = 0;
  for (int i = 0; i < 5000; ++i) {
    const std::uint64_t a = monotonic_now_us();
    const SendStatus s = t->send_frame(f);
    worst_call = std::max(worst_call, monotonic_now_us() - a);
    if (s == SendStatus::kSent) ++sent;
    if (s == SendStatus::kQueueFull) ++full;
    if (s == SendStatus::kError) ++errors;
  }
  return check("enobufs_nonblocking",
               full > 0 && errors == 0 && worst_call < 20000 &&
                   t->counters().queue_full == static_cast<std::uint64_t>(full),
               "sent " + std::to_string(sent) + ", queue full " + std::to_string(full) +
                   " (counted " + std::to_string(t->counters().queue_full) + "), errors " +
                   std::to_string(errors) + ", slowest send call " + std::to_string(worst_call) +
                   " us");
}

int run_errframes(const std::string& iface) {
  auto listener = open_transport("socketcan:" + iface);
  auto sender = open_transport("socketcan:" + iface);
  const CanFrame busoff = make_error_frame(kErrBusOff | kErrCounters, 0, 255, 0);
  const SendStatus s = sender->send_frame(busoff);
  if (s != SendStatus::kSent) {
    std::printf("CHECK error_frames SKIP kernel refused an error frame from user space (%s)\n",
                sender->last_error().c_str());
    return 0;
  }
  const auto got = collect(*listener, 200);
  ActuatorClientConfig config;
  ActuatorClient client(config);
  client.enable(1);
  bool decoded = false;
  for (const auto& r : got) {
    const BusErrorEvent e = decode_error_frame(r.frame);
    decoded = decoded || (e.bus_off && e.tx_errors == 255);
    client.on_frame(r.frame, 1000);
  }
  return check(
      "error_frames",
      decoded && client.state() == ClientState::kFault &&
          client.health(1000).fault == FaultCause::kBusOff,
      std::to_string(got.size()) + " frame(s) received, client " + describe(client.state()));
}

// Fixed traffic for the candump comparison: classic, extended, remote, FD and an error frame.
int run_traffic(const std::string& url) {
  auto t = open_transport(url);
  int failures = 0;
  for (const char* text :
       {"123#DEADBEEF", "12345678#00112233", "7FF#", "5A1#R", "5A1#R3", "081#3081000000000000",
        "123##1DEAD", "301##0112233445566778899AABBCCDDEEFF00", "302##5000102030405060708090A0B",
        "20000040#0000000000000000"}) {
    CanFrame f;
    std::string error;
    parse_frame_text(text, f, error);
    if (t->send_frame(f) != SendStatus::kSent) {
      std::printf("could not send %s: %s\n", text, t->last_error().c_str());
      ++failures;
    }
    usleep(2000);
  }
  return failures;
}

int run_dump(const std::string& url, int count) {
  auto t = open_transport(url);
  CandumpWriter w(std::cout, t->interface_name());
  int n = 0;
  std::vector<ReceivedFrame> rx;
  const std::uint64_t end = monotonic_now_us() + 10'000'000;
  while (n < count && monotonic_now_us() < end && !g_stop) {
    rx.clear();
    t->receive(rx, 20);
    for (const auto& r : rx) {
      w.write(r.frame, r.timestamp_us);
      ++n;
    }
    std::cout.flush();
  }
  return n == count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const std::string cmd = argc > 1 ? argv[1] : "";
  const std::string arg = argc > 2 ? argv[2] : "";
  try {
    if (cmd == "node" && argc >= 4)
      return run_node(arg, std::stod(argv[3]), argc > 4 && std::string(argv[4]) == "fd");
    if (cmd == "host" && argc >= 5) {
      return run_host(arg, std::stod(argv[3]), std::stod(argv[4]),
                      argc > 5 && std::string(argv[5]) == "fd");
    }
    if (cmd == "filters") return run_filters(arg);
    if (cmd == "enobufs") return run_enobufs(arg);
    if (cmd == "errframes") return run_errframes(arg);
    if (cmd == "traffic") return run_traffic(arg);
    if (cmd == "dump" && argc >= 4) return run_dump(arg, std::stoi(argv[3]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "can_probe: %s\n", e.what());
    return 3;
  }
  std::fprintf(stderr, "usage: can_probe node|host|filters|enobufs|errframes|traffic|dump ...\n");
  return 2;
}
