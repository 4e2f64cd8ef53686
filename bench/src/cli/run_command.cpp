// `swimbench run CONFIG --out DIR [--resume]`: a closed-loop experiment on the simulated plant
// (trial/experiment.hpp). Progress on stderr, one line per trial. The e-stop: `e` and Enter on
// the terminal, or Ctrl-C: the trial in flight vents the actuators and is recorded as aborted,
// the experiment stops, and --resume continues it.
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "lcm_estop.hpp"
#include "run_support.hpp"
#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/nodes/lcm_trial.hpp"
#include "swimbench/bench/trial/experiment.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;
namespace opt = swimbench::optimizer;

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) {
  g_signal = sig;
}

}  // namespace

EstopSources::EstopSources(bool keyboard, const std::string& lcm_url, bool listen_lcm) {
  if (listen_lcm) lcm_ = std::make_unique<LcmEstopListener>(lcm_url);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (keyboard && ::isatty(STDIN_FILENO)) {
    keyboard_ = std::thread([this] {
      char line[64];
      while (!quit_) {
        pollfd p{STDIN_FILENO, POLLIN, 0};
        if (::poll(&p, 1, 100) <= 0) continue;
        if (!std::fgets(line, sizeof line, stdin)) return;
        if (line[0] == 'e' || line[0] == 'E') {
          std::lock_guard<std::mutex> lock(mutex_);
          reason_ = "e-stop (keyboard)";
        }
      }
    });
  }
}

EstopSources::~EstopSources() {
  quit_ = true;
  if (keyboard_.joinable()) keyboard_.join();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

std::string EstopSources::poll() {
  const int sig = g_signal.load();
  if (sig != 0) return sig == SIGINT ? "e-stop (Ctrl-C)" : "stopped by SIGTERM";
  if (lcm_) {
    std::string why = lcm_->poll();
    if (!why.empty()) return why;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return reason_;
}

void print_progress(const TrialProgress& p) {
  if (p.valid)
    std::fprintf(stderr, "trial %d of %d (%s): efficiency %.4f, best %.4f%s, %.0f s left\n",
                 p.index + 1, p.budget, p.kind.c_str(), p.efficiency, p.best,
                 p.stored ? " (stored)" : "", p.seconds_left);
  else
    std::fprintf(stderr, "trial %d of %d (%s): invalid: %s%s\n", p.index + 1, p.budget,
                 p.kind.c_str(), p.reason.c_str(), p.stored ? " (stored)" : "");
}

int run_and_summarise(const RunRequest& q, std::ostream& os) {
  os.flush();  // progress goes to stderr: keep the two in order on a terminal
  const bool over_lcm = q.target != RunRequest::Target::InProcess;
  std::unique_ptr<EstopSources> sources;
  std::unique_ptr<LcmTrialRunner> runner;
  try {
    sources = std::make_unique<EstopSources>(true, q.listen_lcm || over_lcm ? q.lcm_url : "",
                                             q.listen_lcm || over_lcm);
    if (over_lcm) {
      // The host's view of the robot (shapes, body, tank, camera rate): the experiment's own copy
      // on --resume.
      ExperimentConfig ec = read_experiment_config(q.config);
      if (q.resume) {
        ec.plant = q.out / "plant.yaml";
        ec.actuate.reset();
        if (fs::exists(q.out / "actuate.yaml")) ec.actuate = q.out / "actuate.yaml";
      }
      LcmTrialSetup setup;
      setup.lcm_url = q.lcm_url;
      // The host's view: the plant file's tank, camera and body, the lab's actuator model.
      setup.plant = host_view(ec, read_plant_config(ec.plant.string()));
      setup.simulation = q.target == RunRequest::Target::SimulatedNodes;
      setup.reposition = [](const std::string& why) {
        std::fprintf(stderr, "%s: put it back in the middle of the tank, then press Enter\n",
                     why.c_str());
        char line[16];
        if (!std::fgets(line, sizeof line, stdin)) return;
      };
      runner = std::make_unique<LcmTrialRunner>(setup);
    }
  } catch (const std::runtime_error& e) {
    std::cerr << "swimbench run: LCM: " << e.what() << "\n";
    return 1;
  }
  EstopSources& estop = *sources;
  ExperimentHooks hooks;
  hooks.abort_requested = [&estop] { return estop.poll(); };
  hooks.progress = [&runner](const TrialProgress& p) {
    print_progress(p);
    if (runner) runner->publish_result(p);
  };
  hooks.log = [](const std::string& s) { std::fprintf(stderr, "  %s\n", s.c_str()); };
  if (runner)
    hooks.run_trial = [&runner](const TrialSpec& spec, const opt::FluidModel& fluid,
                                const SimulatedFaults&) { return runner->run(spec, fluid); };
  const ExperimentSummary s = run_experiment(q.config, q.out, q.resume, hooks, q.overrides);
  const fs::path& out = q.out;
  auto num = [](const std::optional<double>& v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4f", v ? *v : std::nan(""));
    return std::string(v ? b : "-");
  };
  os << "\n| quantity | value |\n|---|---|\n"
     << "| trials (valid) | " << s.trials << " (" << s.valid_trials << ") |\n"
     << "| open-loop model optimum, measured | " << num(s.open_loop_efficiency) << " |\n"
     << "| best measured | " << num(s.best_efficiency) << " (trial " << s.best_trial << ") |\n"
     << "| plant's own optimum, measured | " << num(s.plant_optimum_efficiency) << " |\n";
  if (s.open_loop_efficiency && s.best_efficiency)
    os << "| best / open loop | " << num(*s.best_efficiency / *s.open_loop_efficiency) << " |\n";
  if (s.plant_optimum_efficiency && s.best_efficiency)
    os << "| best / plant optimum | " << num(*s.best_efficiency / *s.plant_optimum_efficiency)
       << " |\n";
  if (s.grade_tolerance)
    os << "| grade | " << (s.grade_failed ? "FAILED: above the plant optimum beyond" : "ok, within")
       << " the spread (" << num(*s.grade_tolerance) << ") |\n";
  os << "| trials to 95 % of the plant optimum | "
     << (s.trials_to_95_percent > 0 ? std::to_string(s.trials_to_95_percent) : "not reached")
     << " |\n";
  os << "| trials to 1.15x open loop and 95 % of the plant optimum | "
     << (s.trials_to_target > 0 ? std::to_string(s.trials_to_target) : "not reached") << " |\n";
  os << (out / "summary.json").string() << "\n";
  if (s.stopped) {
    os << "stopped: " << s.stop_reason << "; `--resume` continues the experiment\n";
    if (!s.rig_lost) return 3;
    std::cerr << "swimbench run: stopped: " << s.stop_reason << "\n";
    return 1;
  }
  return 0;
}

void add_run_command(CLI::App& app, int& status) {
  auto config = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto gait = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  auto trials = std::make_shared<int>(0);
  auto lcm_url = std::make_shared<std::string>();
  auto nodes = std::make_shared<std::string>("none");
  CLI::App* c = app.add_subcommand(
      "run", "Refine a gait in closed loop on the simulated plant (trials in an SQLite store)");
  c->add_option("config", *config, "experiment configuration (examples/demo.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", *out, "experiment directory")->required();
  c->add_option("--gait", *gait, "the open-loop gait instead of the configuration's")
      ->check(CLI::ExistingFile);
  c->add_option("--trials", *trials, "the trial budget instead of the configuration's")
      ->check(CLI::Range(1, 1000));
  c->add_flag("--resume", *resume, "continue the experiment in --out after a crash or a kill");
  c->add_option("--lcm-url", *lcm_url, "also stop on ESTOP from this LCM provider");
  c->add_option("--nodes", *nodes,
                "none: trials in this process; sim: over LCM against the simulated set's running "
                "nodes (swimbench launch); tank: over LCM against the tank's actuate and track")
      ->check(CLI::IsMember({"none", "sim", "tank"}));
  add_channel_prefix_option(c);
  c->callback([config, out, gait, resume, trials, lcm_url, nodes, &status] {
    RunRequest q;
    q.config = *config;
    q.out = *out;
    q.resume = *resume;
    if (!gait->empty()) q.overrides.gait = fs::path(*gait);
    if (*trials > 0) q.overrides.trials = *trials;
    q.lcm_url = *lcm_url;
    q.listen_lcm = !lcm_url->empty();
    q.target = *nodes == "sim"    ? RunRequest::Target::SimulatedNodes
               : *nodes == "tank" ? RunRequest::Target::Tank
                                  : RunRequest::Target::InProcess;
    status = guarded_run("swimbench run", [&] { return run_and_summarise(q, std::cout); });
  });
}

}  // namespace swimbench::bench
