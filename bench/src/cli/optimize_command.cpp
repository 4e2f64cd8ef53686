#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "optimize_support.hpp"
#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/command_planner.hpp"

namespace swimbench::bench {

using nlohmann::json;
using namespace swimbench::optimizer;

namespace {
struct OptimizeArgs {
  std::string swimmer, re = "low", direction = "x", init, out, algorithm = "slsqp",
                       gradient = "exact", plant_config;
  double period_s = 1.0;
  int control_points = 10, segments = 100, max_evaluations = 400, threads = 2;
  double clearance = 0.02, drag_ratio = 2.0, slenderness = 100.0;
  bool straight = false, verbose = false;
};
// `--plant-config`: the best the closed loop could reach on the simulated plant, optimised on the
// plant's own truth (its actuators' shapes times their gains, their lag, its water) within the
// envelope; written as the setpoints the host would send. Only to grade refinement in simulation.
int run_plant_optimum(const OptimizeArgs& a) {
  try {
    const bench::PlantSetup plant = read_plant_config(a.plant_config);
    const int m = static_cast<int>(plant.plant.actuator_shapes.size());
    // From the open-loop gait when one is given (the best of it and two travelling waves).
    Eigen::MatrixXd start = Eigen::MatrixXd::Zero(1000, m);
    if (!a.init.empty())
      start = command_setpoints(plant, read_gait_file(a.init), 1000).cwiseMax(-1.0).cwiseMin(1.0);
    if (!a.out.empty() && ::access(std::filesystem::absolute(a.out).parent_path().c_str(), W_OK)) {
      std::cerr << "swimbench optimize: " << a.out << ": cannot write there\n";
      return 2;
    }
    PlannerOptions po;
    po.period_s = a.period_s;
    const CommandPlan plan = plant_optimum(plant, start, 1.0, po);
    json doc = to_json(plan.command);
    doc["result"] = {{"plant_config", a.plant_config},
                     {"efficiency_on_plant_truth", plan.predicted_efficiency},
                     {"envelope_scale", plan.envelope_scale},
                     {"evaluations", plan.evaluations},
                     {"termination", plan.termination}};
    if (!a.out.empty()) write_json_file(a.out, doc);
    std::cout << "plant optimum of " << a.plant_config << ": efficiency "
              << plan.predicted_efficiency << " on the plant's own truth (envelope scale "
              << plan.envelope_scale << ", " << plan.evaluations << " evaluations, "
              << plan.termination << ")\n";
    if (a.out.empty()) std::cout << doc.dump(2) << "\n";
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "swimbench optimize: " << e.what() << "\n";
    return 2;
  } catch (const GaitFileError& e) {
    std::cerr << "swimbench optimize: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "swimbench optimize: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void add_optimize_command(CLI::App& app, int& status) {
  auto a = std::make_shared<OptimizeArgs>();
  auto* cmd = app.add_subcommand("optimize", "Co-optimise design and gait for efficiency (NLopt)");
  cmd->add_option("--swimmer", a->swimmer, "three-link, serpenoid, modes:N or flexible");
  cmd->add_option("--plant-config", a->plant_config,
                  "optimise the simulated plant's setpoints on its own true parameters (grading)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--period", a->period_s, "with --plant-config: the gait period, seconds")
      ->check(CLI::Range(0.1, 60.0));
  cmd->add_option("--re", a->re, "low or high")->check(CLI::IsMember({"low", "high"}));
  cmd->add_option("--direction", a->direction, "x, y or theta")
      ->check(CLI::IsMember({"x", "y", "theta"}));
  cmd->add_option("--init", a->init, "start from this gait file");
  cmd->add_option("--out", a->out, "write the optimum here (a gait file with a result object)");
  cmd->add_option("--control-points", a->control_points, "control points per mode and gait")
      ->check(CLI::Range(4, 40));
  cmd->add_option("--segments", a->segments, "body segments N")->check(CLI::Range(4, 10000));
  cmd->add_option("--algorithm", a->algorithm, "slsqp, mma, ccsaq or lbfgs");
  cmd->add_option("--clearance", a->clearance, "self-collision clearance in L (0: off)")
      ->check(CLI::Range(0.0, 0.12));
  cmd->add_option("--drag-ratio", a->drag_ratio, "low Re drag ratio")->check(CLI::PositiveNumber);
  cmd->add_option("--slenderness", a->slenderness, "high Re length over radius")
      ->check(CLI::Range(1.0, 1e6));
  cmd->add_option("--max-evaluations", a->max_evaluations, "objective evaluations at most")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--gradient", a->gradient,
                  "exact, lie-bracket (the paper's: the displacement's gradient from the "
                  "Lie-bracket estimate) or differences")
      ->check(CLI::IsMember(std::vector<std::string>{describe(GradientKind::kExact),
                                                     describe(GradientKind::kLieBracket),
                                                     describe(GradientKind::kDifferences)}));
  cmd->add_option("--threads", a->threads, "threads for gradients taken by differences")
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--straight", a->straight, "hold the net motion in the other directions at zero");
  cmd->add_flag("--verbose", a->verbose, "one line per iteration");
  cmd->callback([a, &status] {
    if (!a->plant_config.empty()) {
      status = run_plant_optimum(*a);
      return;
    }
    if (a->swimmer.empty()) {
      std::cerr << "swimbench optimize: --swimmer is required (or --plant-config)\n";
      status = 2;
      return;
    }
    OptimizeRequest req;
    req.swimmer = a->swimmer;
    req.fluid = {a->re == "high" ? Regime::High : Regime::Low, a->drag_ratio, a->slenderness};
    req.init = a->init;
    req.out = a->out;
    req.control_points = a->control_points;
    req.options.direction = parse_direction(a->direction);
    req.options.algorithm = a->algorithm;
    req.options.gradient = parse_gradient_kind(a->gradient);
    req.options.threads = a->threads;
    req.options.segments = a->segments;
    req.options.clearance = a->clearance;
    req.options.straight = a->straight;
    req.options.max_evaluations = a->max_evaluations;
    const bool tty = ::isatty(STDERR_FILENO);
    if (a->verbose || tty) {
      const bool verbose = a->verbose;
      req.options.progress = [verbose](const OptimizeProgress& p) {
        if (verbose)
          std::fprintf(stderr,
                       "iter %4d  efficiency %.6f  best feasible %.6f  min distance %.4f  %.1f s\n",
                       p.iteration, p.efficiency, p.best, p.min_distance, p.seconds);
        else
          std::fprintf(stderr, "\r  iteration %d, efficiency %.5f (best %.5f), %.1f s   ",
                       p.iteration, p.efficiency, p.best, p.seconds);
      };
    }
    if (tty && !a->verbose) req.search_done = [] { std::fprintf(stderr, "\n"); };
    status = run_optimize(req, std::cout, std::cerr);
  });
}

}  // namespace swimbench::bench
