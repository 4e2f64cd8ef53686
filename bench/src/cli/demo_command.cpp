// `swimbench demo [--out DIR] [--trials N]`: the main job. The model's two-mode optimum at low Re
// (as `swimbench optimize` finds it), then a closed-loop experiment with it on the simulated
// plant of examples/mismatch-plant.yaml (a robot the model gets wrong), then the report. The plant,
// the host's actuator client and the tracker run in this one process in simulated time.
#include <ctime>
#include <filesystem>
#include <iostream>

#include "optimize_support.hpp"
#include "run_support.hpp"
#include "swimbench/bench/commands.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;

std::string default_out() {
  char b[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(b, sizeof b, "swimbench-demo-%Y%m%d-%H%M%S", std::localtime(&t));
  return b;
}

int run_demo(std::string out, const std::string& config, int trials) {
  if (out.empty()) out = default_out();
  const fs::path dir(out);
  if (fs::exists(dir / "trials.sqlite")) {
    std::cerr << "swimbench demo: " << out
              << " already holds an experiment (`swimbench run CONFIG --out DIR --resume` "
                 "continues one)\n";
    return 2;
  }
  fs::create_directories(dir);
  std::cout << "swimbench demo: closed-loop gait refinement on the simulated plant\n"
            << "  plant: " << config << " (its mismatch with the model is the point)\n"
            << "  out:   " << fs::absolute(dir).string() << "\n\n"
            << "1. the model optimum: swimbench optimize --swimmer modes:2 --re low\n";
  OptimizeRequest req;
  req.swimmer = "modes:2";
  req.fluid.re = optimizer::Regime::Low;
  req.out = (dir / "model_optimum.json").string();
  req.options.threads = 1;
  const int st = run_optimize(req, std::cout, std::cerr);
  if (st != 0) return st;
  std::cout << "\n2. the closed loop: swimbench run " << config << " --out " << out << " --gait "
            << req.out << "\n";
  ExperimentOverrides o;
  o.gait = fs::path(req.out);
  if (trials > 0) o.trials = trials;
  const int rs = guarded_run("swimbench demo",
                             [&] { return run_and_summarise(config, dir, false, o, std::cout); });
  if (rs != 0 && rs != 3) return rs;
  std::cout << "\n3. the report: swimbench report " << out << "\n";
  const int rep = write_experiment_report(out, "", std::cout);
  return rep != 0 ? rep : rs;
}

}  // namespace

void add_demo_command(CLI::App& app, int& status) {
  auto out = std::make_shared<std::string>();
  auto config = std::make_shared<std::string>(std::string(SWIMBENCH_EXAMPLES_DIR) + "/demo.yaml");
  auto trials = std::make_shared<int>(0);
  CLI::App* c = app.add_subcommand(
      "demo", "The main job: model optimum, closed-loop refinement on the simulated plant, report");
  c->add_option("--out", *out, "experiment directory (default swimbench-demo-DATE-TIME)");
  c->add_option("--config", *config, "experiment configuration")->check(CLI::ExistingFile);
  c->add_option("--trials", *trials, "trial budget instead of the configuration's")
      ->check(CLI::Range(1, 1000));
  c->callback([out, config, trials, &status] { status = run_demo(*out, *config, *trials); });
}

}  // namespace swimbench::bench
