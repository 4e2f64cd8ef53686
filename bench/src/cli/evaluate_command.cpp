#include <iostream>
#include <memory>

#include "evaluation_output.hpp"
#include "swimbench/bench/commands.hpp"

namespace swimbench::bench {

using namespace swimbench::optimizer;

namespace {
struct EvaluateArgs {
  std::string file;
  int segments = 100;
  std::string direction = "x";
  int time_samples = 100;
  double tolerance = 1e-9;
  bool json = false;
};

Direction parse_direction(const std::string& d) {
  if (d == "y") return Direction::Y;
  if (d == "theta") return Direction::Theta;
  return Direction::X;
}
}  // namespace

void add_evaluate_command(CLI::App& app, int& status) {
  auto args = std::make_shared<EvaluateArgs>();
  auto* cmd =
      app.add_subcommand("evaluate", "Evaluate one gait file: displacement, cost, efficiency");
  cmd->add_option("file", args->file, "gait file (swimbench.gait/1)")->required();
  cmd->add_option("--segments", args->segments, "body segments N")->check(CLI::Range(2, 100000));
  cmd->add_option("--direction", args->direction, "target direction of the efficiency")
      ->check(CLI::IsMember({"x", "y", "theta"}));
  cmd->add_option("--time-samples", args->time_samples, "time samples for cost and Lie bracket")
      ->check(CLI::Range(4, 100000));
  cmd->add_option("--tolerance", args->tolerance, "SE(2) integration tolerance per step")
      ->check(CLI::Range(1e-14, 1e-2));
  cmd->add_flag("--json", args->json, "print one JSON object (formats.md)");
  cmd->callback([args, &status] {
    GaitFile file;
    try {
      file = read_gait_file(args->file);
    } catch (const GaitFileError& e) {
      std::cerr << "swimbench evaluate: " << e.what() << "\n";
      status = 2;
      return;
    }
    EvaluationOptions options;
    options.time_samples = args->time_samples;
    options.tolerance = args->tolerance;
    options.direction = parse_direction(args->direction);
    const SwimmerModel model(file.modes, file.fluid, args->segments);
    Evaluation e;
    try {
      e = evaluate(model, file.make_gait(), options);
    } catch (const EvaluationRefused& refused) {
      std::cerr << "swimbench evaluate: " << args->file << ": refused: " << refused.what() << "\n";
      status = 2;
      return;
    }
    if (args->json) {
      std::cout << evaluation_json(e, file.fluid, options).dump() << "\n";
    } else {
      std::cout << args->file << "\n";
      print_evaluation(std::cout, e, file);
    }
    status = 0;
  });
}

}  // namespace swimbench::bench
