// `swimbench run CONFIG --out DIR [--resume]`: a closed-loop refinement experiment on the
// simulated plant. Trial 0 runs the open-loop gait; then BOBYQA refines it on measured
// efficiency (gait_refiner.hpp). Every trial is committed to DIR/trials.sqlite as it ends; after a
// crash or a kill, --resume replays the search against the stored trials (the search is
// deterministic) and continues with the first trial not stored, so none is repeated or lost.
// At the end: DIR/best_gait.json and DIR/summary.json.
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "../plant/yaml_reader.hpp"
#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/trial/gait_refiner.hpp"
#include "swimbench/bench/trial/simulated_trial.hpp"
#include "swimbench/bench/trial/trial_store.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;
namespace opt = swimbench::optimizer;

struct RunConfig {
  fs::path plant, gait;
  double period_s = 1.0;
  int trials = 12;
  int measure_cycles = 3;
};

RunConfig read_run_config(const std::string& path) {
  const YamlReader r{path};
  const YAML::Node root = r.load();
  r.only(root, "", {"plant", "gait", "period_s", "trials", "measure_cycles"});
  RunConfig c;
  const fs::path here = fs::path(path).parent_path();
  for (const char* key : {"plant", "gait"}) {
    if (!root[key] || !root[key].IsScalar())
      throw PlantConfigError(path, key, "a file name (relative to this file)");
    const fs::path p = here / root[key].as<std::string>();
    if (!fs::exists(p)) throw PlantConfigError(path, key, "an existing file (" + p.string() + ")");
    (std::string(key) == "plant" ? c.plant : c.gait) = p;
  }
  c.period_s = r.number(root["period_s"], "period_s", 1.0, 0.1, 60);
  c.trials = static_cast<int>(r.number(root["trials"], "trials", 12, 1, 1000));
  c.measure_cycles = static_cast<int>(r.number(root["measure_cycles"], "measure_cycles", 3, 1, 50));
  return c;
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int run_experiment(const std::string& config_path, const fs::path& dir, bool resume) {
  const RunConfig cfg = read_run_config(config_path);
  const PlantSetup plant = read_plant_config(cfg.plant.string());
  const opt::GaitFile start = opt::read_gait_file(cfg.gait);
  const fs::path store_path = dir / "trials.sqlite";
  if (!resume && fs::exists(store_path)) {
    std::cerr << "swimbench run: " << dir.string()
              << " already holds an experiment; --resume continues it\n";
    return 2;
  }
  if (resume && !fs::exists(store_path)) {
    std::cerr << "swimbench run: nothing to resume in " << dir.string() << "\n";
    return 2;
  }
  fs::create_directories(dir);
  TrialStore store(store_path.string());
  if (!resume) {
    fs::copy_file(config_path, dir / "config.yaml", fs::copy_options::overwrite_existing);
    store.set_meta("version", SWIMBENCH_VERSION);
    store.set_meta("config", fs::absolute(config_path).string());
  }
  const std::vector<StoredTrial> done = store.trials();
  int next = 0;
  const auto t0 = std::chrono::steady_clock::now();
  int ran = 0;
  auto trial = [&](const std::vector<double>& p) {
    const int i = next++;
    StoredTrial t;
    if (i < static_cast<int>(done.size())) {
      t = done[static_cast<std::size_t>(i)];
      // The search is deterministic: a different point here means a different experiment.
      for (std::size_t k = 0; k < p.size(); ++k)
        if (t.parameters.size() != p.size() || std::abs(t.parameters[k] - p[k]) > 1e-12)
          throw TrialStoreError("trial " + std::to_string(i) +
                                " in the store is not the one this search asks for");
    } else {
      TrialSpec spec;
      const opt::GaitFile g = gait_at(start, p);
      spec.modes = g.modes;
      spec.gait = g.make_gait();
      spec.period_s = cfg.period_s;
      spec.measure_cycles = cfg.measure_cycles;
      t.index = i;
      t.kind = i == 0 ? "open-loop" : "refine";
      t.parameters = p;
      t.started_s = now_s();
      const TrialResult r = run_simulated_trial(plant, spec, start.fluid);
      t.finished_s = now_s();
      t.valid = r.valid;
      t.reason = r.reason;
      t.displacement = r.valid ? r.displacement : std::nan("");
      t.cost = r.valid ? r.cost : std::nan("");
      t.efficiency = r.valid ? r.efficiency : std::nan("");
      t.truth_displacement = r.truth_displacement;
      store.record(t);
      ++ran;
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "trial %d of %d: %s%s (%.0f s left at this pace)\n", i + 1, cfg.trials,
                 t.valid ? ("efficiency " + std::to_string(t.efficiency)).c_str()
                         : ("invalid: " + t.reason).c_str(),
                 i < static_cast<int>(done.size()) ? ", stored" : "",
                 ran > 0 ? elapsed / ran * (cfg.trials - i - 1) : 0.0);
    return RefineStep{t.valid, t.valid ? t.efficiency : 0.0};
  };
  const RefineResult best = refine_gait(start, cfg.trials, trial);

  const std::vector<StoredTrial> all = store.trials();
  int valid = 0;
  for (const auto& t : all) valid += t.valid ? 1 : 0;
  const opt::GaitFile best_gait = gait_at(start, best.best);
  opt::write_json_file(dir / "best_gait.json", opt::to_json(best_gait));
  nlohmann::json summary = {
      {"open_loop_efficiency",
       all.empty() || !all[0].valid ? nlohmann::json(nullptr) : nlohmann::json(all[0].efficiency)},
      {"best_efficiency", best.best_efficiency},
      {"trials", static_cast<int>(all.size())},
      {"valid_trials", valid},
      {"best_gait", (dir / "best_gait.json").string()},
      {"best_parameters", best.best}};
  opt::write_json_file(dir / "summary.json", summary);
  std::cout << "open-loop efficiency " << summary["open_loop_efficiency"] << ", best "
            << best.best_efficiency << " after " << all.size() << " trials (" << valid
            << " valid); " << (dir / "summary.json").string() << "\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& status) {
  auto config = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand(
      "run", "Refine a gait in closed loop on the simulated plant (trials in an SQLite store)");
  c->add_option("config", *config, "experiment configuration (examples/refine.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", *out, "experiment directory")->required();
  c->add_flag("--resume", *resume, "continue the experiment in --out after a crash or a kill");
  c->callback([config, out, resume, &status] {
    try {
      status = run_experiment(*config, *out, *resume);
    } catch (const PlantConfigError& e) {
      std::cerr << "swimbench run: " << e.what() << "\n";
      status = 2;
    } catch (const opt::GaitFileError& e) {
      std::cerr << "swimbench run: " << e.what() << "\n";
      status = 2;
    } catch (const TrialStoreError& e) {
      std::cerr << "swimbench run: " << e.what() << "\n";
      status = 1;
    }
  });
}

}  // namespace swimbench::bench
