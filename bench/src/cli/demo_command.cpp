// `swimbench demo [--out DIR] [--trials N] [--multiprocess]`: the main job. The model's two-mode
// optimum at low Re (as `swimbench optimize` finds it), then a closed-loop experiment with it on
// the simulated plant of examples/mismatch-plant.yaml (a robot the model gets wrong), then the
// report. By default the plant, the host's actuator client and the tracker run in this one
// process in simulated time (deterministic, about a second per trial). With --multiprocess the
// plant, actuate and track nodes run as separate processes, and every trial goes over LCM and the
// UDP CAN transport in real time, as at the tank; as root the demo first moves itself into a
// network namespace of its own with a multicast route on loopback, so that nothing leaves the
// machine and no route needs configuring.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "optimize_support.hpp"
#include "run_support.hpp"
#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"
#include "swimbench/bench/trial/trial_store.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;

std::string default_out() {
  char b[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(b, sizeof b, "swimbench-demo-%Y%m%d-%H%M%S", std::localtime(&t));
  return b;
}

struct DemoOptions {
  std::string out, config = std::string(SWIMBENCH_EXAMPLES_DIR) + "/demo.yaml";
  int trials = 0;
  bool multiprocess = false;
};

// The simulated set as child processes; stopped (SIGTERM, then waited for) on destruction.
class NodeProcesses {
 public:
  ~NodeProcesses() {
    for (pid_t p : pids_) ::kill(p, SIGTERM);
    for (pid_t p : pids_) ::waitpid(p, nullptr, 0);
  }
  void start(const std::vector<std::string>& args, const fs::path& log) {
    pids_.push_back(start_child(args, log.string()));
  }
  bool all_alive() const {
    for (pid_t p : pids_)
      if (::waitpid(p, nullptr, WNOHANG) != 0) return false;
    return true;
  }

 private:
  std::vector<pid_t> pids_;
};

// The nodes and the re-run in a namespace go through swimbench itself: the nodes need none of
// this process's image I/O.
std::string swimbench_exe() {
  return swimbench_executable().string();
}

// As root and not yet inside one: run this demo again inside a private network namespace with
// loopback up and a multicast route (what the multi-process tests do). Returns only on failure.
void enter_network_namespace(const DemoOptions& o) {
  std::vector<std::string> args = {
      "unshare",
      "-n",
      "/bin/sh",
      "-c",
      "ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo && "
      "exec env SWIMBENCH_DEMO_NETNS=1 \"$0\" \"$@\"",
      swimbench_exe(),
      "demo",
      "--multiprocess",
      "--out",
      fs::absolute(o.out).string(),
      "--config",
      fs::absolute(o.config).string()};
  if (o.trials > 0) {
    args.push_back("--trials");
    args.push_back(std::to_string(o.trials));
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execvp("unshare", argv.data());
  std::cerr << "swimbench demo: cannot enter a network namespace (unshare: " << std::strerror(errno)
            << "); running in this one\n";
}

int run_demo(DemoOptions o) {
  if (o.out.empty()) o.out = default_out();
  if (o.multiprocess && ::geteuid() == 0 && !std::getenv("SWIMBENCH_DEMO_NETNS"))
    enter_network_namespace(o);
  const fs::path dir(o.out);
  if (TrialStore::exists((dir / "trials.sqlite").string())) {
    std::cerr << "swimbench demo: " << o.out
              << " already holds an experiment (`swimbench run CONFIG --out DIR --resume` "
                 "continues one)\n";
    return 2;
  }
  fs::create_directories(dir);
  std::cout << "swimbench demo: closed-loop gait refinement on the simulated plant\n"
            << "  configuration: " << o.config
            << " (the plant's mismatch with the model is the point)\n"
            << "  out:           " << fs::absolute(dir).string() << "\n"
            << "  trials:        "
            << (o.multiprocess
                    ? "over LCM and CAN (UDP) against plant, actuate and track processes, "
                      "real time"
                    : "in this process, simulated time")
            << "\n\n1. the model optimum: swimbench optimize --swimmer modes:2 --re low\n";
  OptimizeRequest req;
  req.swimmer = "modes:2";
  req.fluid.re = optimizer::Regime::Low;
  req.out = (dir / "model_optimum.json").string();
  req.options.threads = 1;
  const int st = run_optimize(req, std::cout, std::cerr);
  if (st != 0) return st;

  RunRequest q;
  q.config = o.config;
  q.out = dir;
  q.overrides.gait = fs::path(req.out);
  if (o.trials > 0) q.overrides.trials = o.trials;
  NodeProcesses nodes;
  if (o.multiprocess) {
    // ttl=0 keeps every packet on this machine; camera frames need a large receive buffer.
    ::setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304", 0);
    const ExperimentConfig cfg = read_experiment_config(o.config);
    const std::string exe = swimbench_exe(),
                      calib = fs::absolute(dir / "calibration.yaml").string();
    fs::create_directories(dir / "nodes");
    fs::remove(calib);
    std::cout << "\n   nodes: plant, actuate, track (logs in " << (dir / "nodes").string() << ")\n";
    nodes.start({exe, "plant", "--can", "udp:127.0.0.1:29101@29100", "--config", cfg.plant.string(),
                 "--write-calibration", calib},
                dir / "nodes/plant.log");
    nodes.start({exe, "actuate", "--can", "udp:127.0.0.1:29100@29101", "--config",
                 cfg.actuate->string()},  // the lab's model of the robot, as the experiment's
                dir / "nodes/actuate.log");
    for (int i = 0; i < 100 && !fs::exists(calib); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!fs::exists(calib) || !nodes.all_alive()) {
      std::cerr << "swimbench demo: the plant node did not start (see " << (dir / "nodes").string()
                << ")\n";
      return 1;
    }
    // The tracker uses the lab's calibration when the experiment names one, as at the tank.
    const std::string track_calib =
        cfg.calibration ? fs::absolute(*cfg.calibration).string() : calib;
    nodes.start({exe, "track", "lcm:CAMERA", "--calib", track_calib, "--publish", "BODY_STATE",
                 "--out", "/dev/null"},
                dir / "nodes/track.log");
    // The session's log, without the camera's frames (5 MB a second): everything else on LCM.
    nodes.start({"/usr/bin/lcm-logger", "-q", "--invert-channels", "--channel=CAMERA",
                 fs::absolute(dir / "session.lcm").string()},
                dir / "nodes/logger.log");
    q.target = RunRequest::Target::SimulatedNodes;
  }
  std::cout << "\n2. the closed loop: swimbench run " << o.config << " --out " << o.out
            << " --gait " << req.out << (o.multiprocess ? " --nodes sim" : "") << "\n";
  const int rs = guarded_run("swimbench demo", [&] { return run_and_summarise(q, std::cout); });
  if (rs != 0 && rs != 3) return rs;
  std::cout << "\n3. the report: swimbench report " << o.out << "\n";
  const int rep = write_experiment_report(o.out, "", std::cout);
  return rep != 0 ? rep : rs;
}

}  // namespace

void add_demo_command(CLI::App& app, int& status) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* c = app.add_subcommand("demo", imaging_description("demo"));
  c->add_option("--out", o->out, "experiment directory (default swimbench-demo-DATE-TIME)");
  c->add_option("--config", o->config, "experiment configuration")->check(CLI::ExistingFile);
  c->add_option("--trials", o->trials, "trial budget instead of the configuration's")
      ->check(CLI::Range(1, 1000));
  c->add_flag("--multiprocess", o->multiprocess,
              "plant, actuate and track as separate processes; trials over LCM in real time");
  add_channel_prefix_option(c);
  c->callback([o, &status] { status = run_demo(*o); });
}

}  // namespace swimbench::bench
