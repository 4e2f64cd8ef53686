// `swimbench design EXPERIMENT_DIR --actuators K`: the next robot's actuators and gait from what
// an experiment identified (trial/next_build_files.hpp), and its figures on the terminal.
#include <cstdio>
#include <iostream>
#include <memory>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/plant/config_error.hpp"
#include "swimbench/bench/trial/experiment.hpp"
#include "swimbench/bench/trial/next_build_files.hpp"

namespace swimbench::bench {
namespace {

struct DesignArguments {
  std::string dir, out;
  int actuators = 0;
  double footprint_min = 0.15;
  std::string profile = "flat";
};

void print_design(const NextBuildReport& r) {
  const NextBuildDesign& d = r.design;
  std::printf(
      "body model: an elastic beam in water, sperm number %.2f at the gait frequency, "
      "%.0f %% of the identified response unexplained, from %d trials\n",
      d.body.params.sperm_number(2 * M_PI / r.period_s), 100 * d.body.relative_residual,
      r.evidence_trials);
  for (std::size_t i = 0; i < d.footprints.size(); ++i)
    std::printf("actuator %zu: footprint %.3f to %.3f of the length (tail 0)\n", i,
                d.footprints[i][0], d.footprints[i][1]);
  std::printf("| | efficiency (%s) |\n|---|---|\n", r.objective.c_str());
  std::printf("| proposed, predicted | %.5g +- %.2g (jackknife over %d fits) |\n",
              d.predicted.efficiency, d.efficiency_spread, d.jackknife_fits);
  std::printf("| built robot, predicted on the same body model | %.5g |\n", d.original.efficiency);
  if (r.measured_best)
    std::printf("| built robot, best trial measured | %.5g |\n", *r.measured_best);
  if (d.self_contact) std::printf("warning: the planned stroke brings the body into contact\n");
  std::printf("written: %s/{design.json,plant.yaml,actuate.yaml,gait.json,experiment.yaml}\n",
              r.out.string().c_str());
}

int run_design(const DesignArguments& a) {
  const std::filesystem::path out =
      a.out.empty() ? std::filesystem::path(a.dir) / "next-build" : std::filesystem::path(a.out);
  try {
    NextBuildRequest q;
    q.actuators = a.actuators;
    q.footprint_min = a.footprint_min;
    q.profile = a.profile == "cosine" ? FootprintProfile::kCosine : FootprintProfile::kFlat;
    print_design(design_from_experiment(a.dir, q, out));
    return 0;
  } catch (const NextBuildError& e) {
    std::cerr << "swimbench design: " << e.what() << "\n";
  } catch (const ExperimentError& e) {
    std::cerr << "swimbench design: " << e.what() << "\n";
  } catch (const ConfigError& e) {
    std::cerr << "swimbench design: " << e.what() << "\n";
  } catch (const TrialStoreError& e) {
    std::cerr << "swimbench design: " << e.what() << "\n";
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "swimbench design: cannot write the proposal: " << e.what() << "\n";
  }
  return 2;
}

}  // namespace

void add_design_command(CLI::App& app, int& status) {
  auto a = std::make_shared<DesignArguments>();
  CLI::App* c = app.add_subcommand(
      "design", "Propose the next robot's actuators and gait from what an experiment measured");
  c->add_option("dir", a->dir, "experiment directory (swimbench run --out)")->required();
  c->add_option("--actuators", a->actuators, "how many actuators the next robot has")->required();
  c->add_option("--footprint-min", a->footprint_min,
                "shortest footprint an actuator may have, body lengths (default 0.15)");
  c->add_option("--profile", a->profile,
                "the actuators' preferred-curvature profile over a footprint: flat (default) or "
                "cosine")
      ->check(CLI::IsMember({"flat", "cosine"}));
  c->add_option("--out", a->out, "where the proposal goes (default DIR/next-build)");
  c->callback([a, &status] { status = run_design(*a); });
}

}  // namespace swimbench::bench
