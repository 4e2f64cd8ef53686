// `swimbench can dump|send`: small can-utils-like tools over the project's transports, so a lab
// can watch and poke the actuator bus (or the simulated plant's UDP bus) with the same URLs the
// nodes use.
#include <atomic>
#include <csignal>
#include <fstream>
#include <iostream>

#include "swimbench/bench/commands.hpp"
#include "swimbench/drivers/can_transport.hpp"
#include "swimbench/drivers/control_loops.hpp"
#include "swimbench/drivers/frame_description.hpp"
#include "swimbench/drivers/frame_text.hpp"

namespace swimbench::bench {
namespace {

namespace drv = swimbench::drivers;

std::atomic<bool> g_stop{false};
extern "C" void stop_dump(int) {
  g_stop = true;
}

struct DumpOptions {
  std::string url;
  std::string log;
  bool decode = false;
  int node = 1;
  int channels = 6;
  bool fd = false;
  long count = 0;
  double seconds = 0;
};

int run_dump(const DumpOptions& o) {
  const drv::ProtocolConfig config{static_cast<std::uint8_t>(o.node), 127,
                                   static_cast<std::uint8_t>(o.channels), o.fd};
  if (const std::string bad = drv::validate(config); !bad.empty() && o.decode) {
    std::cerr << "swimbench can dump: " << bad << "\n";
    return 2;
  }
  auto transport = drv::open_transport(o.url);
  std::ofstream log;
  if (!o.log.empty()) {
    log.open(o.log, std::ios::app);
    if (!log) {
      std::cerr << "swimbench can dump: cannot write " << o.log << "\n";
      return 1;
    }
  }
  const drv::ActuatorProtocol protocol(config);
  std::signal(SIGINT, stop_dump);
  std::signal(SIGTERM, stop_dump);
  const std::uint64_t end =
      o.seconds > 0 ? drv::monotonic_now_us() + static_cast<std::uint64_t>(o.seconds * 1e6) : 0;
  long seen = 0;
  std::vector<drv::ReceivedFrame> rx;
  while (!g_stop && (o.count == 0 || seen < o.count) &&
         (end == 0 || drv::monotonic_now_us() < end)) {
    rx.clear();
    if (!transport->receive(rx, 50)) {
      std::cerr << "swimbench can dump: " << transport->last_error() << "\n";
      return 1;
    }
    for (const drv::ReceivedFrame& r : rx) {
      drv::CandumpRecord rec;
      rec.seconds = static_cast<std::int64_t>(r.timestamp_us / 1000000);
      rec.microseconds = static_cast<std::uint32_t>(r.timestamp_us % 1000000);
      rec.interface = transport->interface_name();
      rec.frame = r.frame;
      const std::string line = drv::format_candump_line(rec);
      if (log.is_open()) log << line << '\n';
      std::cout << line;
      if (o.decode) std::cout << "  -- " << drv::describe_frame(protocol, r.frame);
      std::cout << '\n';
      if (o.count != 0 && ++seen >= o.count) break;
    }
    std::cout.flush();
    if (log.is_open()) log.flush();
  }
  if (transport->counters().rejected > 0) {
    std::cerr << "swimbench can dump: rejected " << transport->counters().rejected
              << " malformed input(s): " << transport->last_error() << "\n";
  }
  return 0;
}

int run_send(const std::string& url, const std::vector<std::string>& frames) {
  std::vector<drv::CanFrame> parsed;
  for (const std::string& text : frames) {
    drv::CanFrame f;
    std::string error;
    if (!drv::parse_frame_text(text, f, error)) {
      std::cerr << "swimbench can send: '" << text << "': " << error << "\n";
      return 2;
    }
    // Setpoints reach the actuators only through the client's envelope; a hand-typed frame
    // would bypass it, so the command identifiers of every node are refused here.
    const std::uint32_t id = f.arbitration_id();
    const bool command = !f.extended() && !f.error() &&
                         ((id > drv::kCommandBase && id < drv::kCommandBase + 0x80) ||
                          (id > drv::kCommandFdBase && id < drv::kCommandFdBase + 0x80));
    if (command) {
      std::cerr << "swimbench can send: '" << text
                << "' is an actuator command frame; setpoints go through the safety envelope "
                   "(the actuator client), never raw\n";
      return 2;
    }
    parsed.push_back(f);
  }
  auto transport = drv::open_transport(url);
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    if (transport->send_frame(parsed[i]) != drv::SendStatus::kSent) {
      std::cerr << "swimbench can send: '" << frames[i] << "' not sent: " << transport->last_error()
                << "\n";
      return 1;
    }
  }
  return 0;
}

// Bad URLs are bad input (2); a transport that exists but cannot open (no CAN in this kernel,
// port in use) is a failure (1).
int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const drv::TransportError& e) {
    std::cerr << "swimbench can: " << e.what() << "\n";
    const std::string what = e.what();
    const bool bad_url = what.find("unknown CAN transport URL") != std::string::npos ||
                         what.find("expected udp:") != std::string::npos ||
                         what.find("not a number") != std::string::npos ||
                         what.find("out of 1..65535") != std::string::npos ||
                         what.find("not an IPv4") != std::string::npos;
    return bad_url ? 2 : 1;
  }
}

// The operator's e-stop: vents the node(s) at once; only an NMT reset brings them back.
int run_estop(const std::string& url, int node) {
  auto transport = drv::open_transport(url);
  const drv::CanFrame f = drv::ActuatorProtocol::encode_estop(static_cast<std::uint8_t>(node), 0);
  // Sent three times: the node needs one, the bus may lose one to a transient error.
  int sent = 0;
  for (int i = 0; i < 3; ++i) sent += transport->send_frame(f) == drv::SendStatus::kSent ? 1 : 0;
  if (sent == 0) {
    std::cerr << "swimbench can estop: not sent: " << transport->last_error() << "\n";
    return 1;
  }
  std::cout << "e-stop sent to "
            << (node == 0 ? std::string("all nodes") : "node " + std::to_string(node)) << ": "
            << drv::format_frame_text(f) << "\n";
  return 0;
}

}  // namespace

void add_can_command(CLI::App& app, int& status) {
  CLI::App* can = app.add_subcommand("can", "Watch and send CAN frames (candump/cansend syntax)");
  can->require_subcommand(1);

  auto dump = std::make_shared<DumpOptions>();
  CLI::App* d = can->add_subcommand("dump", "Print frames in candump -l syntax");
  d->add_option("url", dump->url, "socketcan:IFACE or udp:HOST:PORT@LOCALPORT")->required();
  d->add_option("--log", dump->log, "also append the candump -l lines to FILE");
  d->add_flag("--decode", dump->decode, "add what each frame means in the actuator protocol");
  d->add_option("--node", dump->node, "node id to decode (1..127)")->check(CLI::Range(1, 127));
  d->add_option("--channels", dump->channels, "actuator channels (1..16)")
      ->check(CLI::Range(1, 16));
  d->add_flag("--fd", dump->fd, "the node uses CAN FD command/status frames");
  d->add_option("--count", dump->count, "stop after N frames")->check(CLI::PositiveNumber);
  d->add_option("--seconds", dump->seconds, "stop after S seconds")->check(CLI::PositiveNumber);
  d->callback([dump, &status] { status = guarded([&] { return run_dump(*dump); }); });

  auto url = std::make_shared<std::string>();
  auto frames = std::make_shared<std::vector<std::string>>();
  CLI::App* s = can->add_subcommand("send", "Send frames given in cansend syntax");
  s->add_option("url", *url, "socketcan:IFACE or udp:HOST:PORT@LOCALPORT")->required();
  s->add_option("frame", *frames, "123#DEADBEEF, 12345678#00, 123#R, 123##1DEAD")->required();
  s->callback(
      [url, frames, &status] { status = guarded([&] { return run_send(*url, *frames); }); });

  auto estop_url = std::make_shared<std::string>();
  auto estop_node = std::make_shared<int>(0);
  CLI::App* e = can->add_subcommand("estop", "Send the e-stop frame: vent now, until an NMT reset");
  e->add_option("url", *estop_url, "socketcan:IFACE or udp:HOST:PORT@LOCALPORT")->required();
  e->add_option("--node", *estop_node, "node id, 0 = every node (default)")
      ->check(CLI::Range(0, 127));
  e->callback([estop_url, estop_node, &status] {
    status = guarded([&] { return run_estop(*estop_url, *estop_node); });
  });
}

}  // namespace swimbench::bench
