// What a command costs before it does anything, measured from outside the process:
//   bench_startup estop SWIMBENCH [RUNS=20]   exec of `swimbench estop` to the ESTOP message's
//                                             receipt here (the listener's clock)
//   bench_startup memory [SECONDS=3]          every node's resident memory as its NODE_STATUS
//                                             reports it
// scripts/bench-startup.sh runs both in a network namespace of their own beside hyperfine.
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <string>
#include <swimbench_lcm/node_status_t.hpp>
#include <vector>

extern char** environ;

namespace {

double now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Seen {
  bool estop = false;
  std::map<std::string, std::int64_t> resident;
  void on_estop(const lcm::ReceiveBuffer*, const std::string&) { estop = true; }
  int undecodable = 0;  // NODE_STATUS of another version (without resident_bytes)
  void on_status(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    swimbench_lcm::node_status_t s;
    if (s.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0)
      ++undecodable;
    else
      resident[s.node] = s.resident_bytes;
  }
};

int estop_latency(lcm::LCM& lcm, const char* swimbench, int runs) {
  Seen seen;
  lcm.subscribe("ESTOP", &Seen::on_estop, &seen);
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    seen.estop = false;
    char* args[] = {const_cast<char*>(swimbench), const_cast<char*>("estop"),
                    const_cast<char*>("--reason"), const_cast<char*>("bench_startup"), nullptr};
    pid_t pid = 0;
    const double t0 = now_ms();
    if (posix_spawn(&pid, swimbench, nullptr, nullptr, args, environ) != 0) {
      std::fprintf(stderr, "bench_startup: cannot start %s\n", swimbench);
      return 1;
    }
    while (!seen.estop && now_ms() - t0 < 2000) lcm.handleTimeout(5);
    if (seen.estop) ms.push_back(now_ms() - t0);
    waitpid(pid, nullptr, 0);
  }
  std::printf("| swimbench estop, exec to ESTOP received | %zu of %d runs | median %.1f ms |\n",
              ms.size(), runs, median(ms));
  return ms.size() == static_cast<std::size_t>(runs) ? 0 : 1;
}

int node_memory(lcm::LCM& lcm, double seconds) {
  Seen seen;
  lcm.subscribe("NODE_STATUS", &Seen::on_status, &seen);
  const double end = now_ms() + seconds * 1e3;
  while (now_ms() < end) lcm.handleTimeout(50);
  for (const auto& [node, bytes] : seen.resident)
    std::printf("| %s node, resident memory (NODE_STATUS) | %.1f MB |\n", node.c_str(),
                static_cast<double>(bytes) / 1048576.0);
  if (seen.undecodable > 0)
    std::printf("| NODE_STATUS of another version (no resident memory field) | %d messages |\n",
                seen.undecodable);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  lcm::LCM lcm;
  if (!lcm.good()) {
    std::fprintf(stderr, "bench_startup: LCM did not start\n");
    return 1;
  }
  if (mode == "estop" && argc > 2)
    return estop_latency(lcm, argv[2], argc > 3 ? std::atoi(argv[3]) : 20);
  if (mode == "memory") return node_memory(lcm, argc > 2 ? std::atof(argv[2]) : 3.0);
  std::fprintf(stderr, "usage: bench_startup estop SWIMBENCH [RUNS] | memory [SECONDS]\n");
  return 2;
}
