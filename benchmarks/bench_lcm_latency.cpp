// Latency of LCM messages from publish (their utime) to receipt here, per channel, and their
// rate: run beside the nodes (scripts/bench-plant.sh runs it in a network namespace).
//   build/release/benchmarks/bench_lcm_latency [--seconds 10] [--channel CAMERA]
#include <sys/time.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

namespace {

std::int64_t now_us() {
  timeval tv{};
  gettimeofday(&tv, nullptr);
  return static_cast<std::int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
}

// Every swimbench message starts with its 8-byte fingerprint, then int64 utime (big-endian).
struct Latency {
  std::vector<double> ms;
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (rbuf->data_size < 16) return;
    const auto* p = static_cast<const std::uint8_t*>(rbuf->data) + 8;
    std::int64_t utime = 0;
    for (int i = 0; i < 8; ++i) utime = (utime << 8) | p[i];
    ms.push_back(static_cast<double>(now_us() - utime) / 1000.0);
  }
};

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1,
                    static_cast<std::size_t>(p / 100 * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10;
  std::string channel = "CAMERA";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--channel")) channel = argv[i + 1];
  }
  lcm::LCM lcm;
  if (!lcm.good()) {
    std::fprintf(stderr, "bench_lcm_latency: LCM did not start\n");
    return 1;
  }
  Latency l;
  lcm.subscribe(channel, &Latency::handle, &l);
  const std::int64_t end = now_us() + static_cast<std::int64_t>(seconds * 1e6);
  while (now_us() < end) lcm.handleTimeout(50);
  std::printf("| %s | %zu messages | %.1f /s | p50 %.2f ms | p99 %.2f ms | max %.2f ms |\n",
              channel.c_str(), l.ms.size(), static_cast<double>(l.ms.size()) / seconds,
              pct(l.ms, 50), pct(l.ms, 99),
              l.ms.empty() ? 0.0 : *std::max_element(l.ms.begin(), l.ms.end()));
  return 0;
}
