// Encode, decode and transport throughput of the CAN stack.
//   build/release/benchmarks/bench_can --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
// Command-stream jitter (200 Hz and 1 kHz, p50/p99/max) is measured by scripts/bench-can-jitter.sh
// over UDP and by the kernel test over vcan (tests/drivers/kernel).
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <unistd.h>

#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/drivers/can_transport.hpp"
#include "swimbench/drivers/cannelloni.hpp"
#include "swimbench/drivers/frame_text.hpp"
#include "swimbench/drivers/node_controller.hpp"

namespace {
using namespace swimbench::drivers;

std::array<std::int16_t, kMaxChannels> pattern() {
  std::array<std::int16_t, kMaxChannels> raw{};
  for (unsigned c = 0; c < kMaxChannels; ++c) raw[c] = static_cast<std::int16_t>(1000 * c - 7000);
  return raw;
}

void EncodeCommandTick(benchmark::State& state) {
  const bool fd = state.range(0) == 1;
  const ActuatorProtocol p({1, 127, 16, fd});
  const auto raw = pattern();
  std::uint8_t counter = 0;
  for (auto _ : state) {
    for (unsigned i = 0; i < frames_per_tick(p.config()); ++i) {
      CanFrame f = p.encode_command(i, counter, raw);
      benchmark::DoNotOptimize(f);
    }
    ++counter;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(fd ? "16 channels, 1 FD frame" : "16 channels, 6 classic frames");
}
BENCHMARK(EncodeCommandTick)->Arg(0)->Arg(1);

void DecodeCommandFrame(benchmark::State& state) {
  const bool fd = state.range(0) == 1;
  const ActuatorProtocol p({1, 127, 16, fd});
  const CanFrame f = p.encode_command(0, 3, pattern());
  for (auto _ : state) {
    DecodedFrame d = p.decode(f);
    benchmark::DoNotOptimize(d);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(DecodeCommandFrame)->Arg(0)->Arg(1);

void NodeControllerHandlesTick(benchmark::State& state) {
  NodeControllerConfig nc;
  nc.protocol = {1, 127, 16, false};
  NodeController node(nc);
  const ActuatorProtocol p(nc.protocol);
  node.boot(0);
  std::uint64_t t = 1000;
  node.on_frame(p.encode_host_heartbeat(), t);
  node.on_frame(ActuatorProtocol::encode_nmt(NmtCommand::kStart, 1), t);
  const auto raw = pattern();
  std::uint8_t counter = 0;
  for (auto _ : state) {
    t += 1000;
    node.on_frame(p.encode_host_heartbeat(), t);
    for (unsigned i = 0; i < 6; ++i) node.on_frame(p.encode_command(i, counter, raw), t);
    counter = static_cast<std::uint8_t>((counter + 1) & 0xF);
    node.tick(t);
    CanFrame out;
    while (node.pop_outbox(out)) benchmark::DoNotOptimize(out);
  }
  if (node.counters().accepted != 6 * state.iterations()) state.SkipWithError("frames refused");
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(NodeControllerHandlesTick);

void CannelloniDatagram6(benchmark::State& state) {
  const ActuatorProtocol p({1, 127, 16, false});
  std::vector<CanFrame> frames;
  for (unsigned i = 0; i < 6; ++i) frames.push_back(p.encode_command(i, 1, pattern()));
  std::vector<std::uint8_t> wire;
  CannelloniDatagram d;
  for (auto _ : state) {
    encode_cannelloni(frames, 7, wire);
    decode_cannelloni(wire, d);
    benchmark::DoNotOptimize(d.frames.data());
  }
  state.SetItemsProcessed(state.iterations() * 6);
  state.SetLabel("encode+decode, frames/s");
}
BENCHMARK(CannelloniDatagram6);

void CandumpLineRoundTrip(benchmark::State& state) {
  const ActuatorProtocol p({1, 127, 16, true});
  CandumpRecord r{1797160000, 123456, "vcan0", p.encode_command(0, 1, pattern())};
  CandumpRecord back;
  std::string error;
  for (auto _ : state) {
    const std::string line = format_candump_line(r);
    parse_candump_line(line, back, error);
    benchmark::DoNotOptimize(back);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("48-byte FD frame, format+parse");
}
BENCHMARK(CandumpLineRoundTrip);

// One frame out and back through two UDP transports on loopback (send, kernel, receive).
void UdpTransportRoundTrip(benchmark::State& state) {
  const int base = 45000 + static_cast<int>(::getpid() % 1000) * 2;
  auto a = open_transport("udp:127.0.0.1:" + std::to_string(base + 1) + "@" + std::to_string(base));
  auto b = open_transport("udp:127.0.0.1:" + std::to_string(base) + "@" + std::to_string(base + 1));
  const CanFrame f = ActuatorProtocol({1, 127, 16, true}).encode_command(0, 1, pattern());
  std::vector<ReceivedFrame> rx;
  for (auto _ : state) {
    a->send_frame(f);
    rx.clear();
    while (rx.empty()) b->receive(rx, 100);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("48-byte FD frame");
}
BENCHMARK(UdpTransportRoundTrip);

}  // namespace

BENCHMARK_MAIN();
