#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "evaluation_output.hpp"
#include "swimbench/bench/commands.hpp"

namespace swimbench::bench {

using nlohmann::json;
using namespace swimbench::optimizer;

namespace {
struct EvaluateArgs {
  std::string file;
  int segments = 100;
  std::string direction = "x";
  int time_samples = 100;
  double tolerance = 1e-9;
  bool json = false, batch = false;
};

EvaluationOptions options_of(const EvaluateArgs& a) {
  EvaluationOptions options;
  options.time_samples = a.time_samples;
  options.tolerance = a.tolerance;
  options.direction = parse_direction(a.direction);
  return options;
}

// EvaluationRefused passes to the caller.
Evaluation evaluate_file(const GaitFile& file, int segments, const EvaluationOptions& options) {
  return evaluate(SwimmerModel(file.modes, file.fluid, segments), file.make_gait(), options);
}

// A line longer than this is refused unread: a gait of 40 modes of 40 points is under 40 kB.
constexpr std::size_t kMaxBatchLine = 1 << 24;

// The answer to one line of `--batch`: the evaluation, or an error naming the field.
json batch_answer(const std::string& text, long line, const EvaluateArgs& a,
                  const EvaluationOptions& options) {
  json answer = {{"line", line}};
  const std::string name = "stdin line " + std::to_string(line);
  try {
    if (text.size() > kMaxBatchLine)
      throw GaitFileError(name, "", "is longer than 16 MiB, not a gait");
    const json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded()) throw GaitFileError(name, "", "is not valid JSON");
    if (doc.is_object() && doc.contains("id")) answer["id"] = doc["id"];
    const GaitFile file = parse_gait_json(doc, name);
    answer["evaluation"] =
        evaluation_json(evaluate_file(file, a.segments, options), file.fluid, options);
  } catch (const GaitFileError& e) {
    answer["error"] = {{"field", e.field()}, {"message", e.what()}};
  } catch (const EvaluationRefused& e) {
    answer["error"] = {{"field", ""}, {"message", name + ": refused: " + e.what()}};
  } catch (const std::exception& e) {  // any other failure ends this line only
    answer["error"] = {{"field", ""}, {"message", name + ": failed: " + e.what()}};
  }
  return answer;
}

// JSON Lines in, one answer per non-blank line out, each flushed so that a program driving the
// command through a pipe can read every answer before it writes the next gait.
int evaluate_batch(std::istream& in, std::ostream& out, const EvaluateArgs& a) {
  std::string text;
  long line = 0, lines = 0, refused = 0;
  const EvaluationOptions options = options_of(a);
  while (std::getline(in, text)) {
    ++line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    const json answer = batch_answer(text, line, a, options);
    ++lines;
    refused += answer.contains("error");
    out << answer.dump() << std::endl;
  }
  if (refused > 0)
    std::cerr << "swimbench evaluate --batch: " << refused << " of " << lines
              << " lines refused (their answers name the field)\n";
  return refused > 0 ? 2 : 0;
}

int evaluate_one(const EvaluateArgs& a) {
  if (a.file.empty()) {
    std::cerr << "swimbench evaluate: a gait file is required (or --batch to read stdin)\n";
    return 2;
  }
  try {
    const GaitFile file = read_gait_file(a.file);
    const EvaluationOptions options = options_of(a);
    const Evaluation e = evaluate_file(file, a.segments, options);
    if (a.json) {
      std::cout << evaluation_json(e, file.fluid, options).dump() << "\n";
    } else {
      std::cout << a.file << "\n";
      print_evaluation(std::cout, e, file);
    }
    return 0;
  } catch (const GaitFileError& e) {
    std::cerr << "swimbench evaluate: " << e.what() << "\n";
  } catch (const EvaluationRefused& refused) {
    std::cerr << "swimbench evaluate: " << a.file << ": refused: " << refused.what() << "\n";
  }
  return 2;
}
}  // namespace

void add_evaluate_command(CLI::App& app, int& status) {
  auto args = std::make_shared<EvaluateArgs>();
  auto* cmd =
      app.add_subcommand("evaluate", "Evaluate one gait file: displacement, cost, efficiency");
  cmd->add_option("file", args->file, "gait file (swimbench.gait/1)");
  cmd->add_flag("--batch", args->batch,
                "read gait objects as JSON Lines on stdin, answer one JSON line each");
  cmd->add_option("--segments", args->segments, "body segments N")->check(CLI::Range(2, 100000));
  cmd->add_option("--direction", args->direction, "target direction of the efficiency")
      ->check(CLI::IsMember({"x", "y", "theta"}));
  cmd->add_option("--time-samples", args->time_samples, "time samples for cost and Lie bracket")
      ->check(CLI::Range(4, 100000));
  cmd->add_option("--tolerance", args->tolerance, "SE(2) integration tolerance per step")
      ->check(CLI::Range(1e-14, 1e-2));
  cmd->add_flag("--json", args->json, "print one JSON object (formats.md)");
  cmd->callback([args, &status] {
    if (args->batch && !args->file.empty()) {
      std::cerr << "swimbench evaluate: --batch reads gaits from stdin; give no file\n";
      status = 2;
      return;
    }
    status = args->batch ? evaluate_batch(std::cin, std::cout, *args) : evaluate_one(*args);
  });
}

}  // namespace swimbench::bench
