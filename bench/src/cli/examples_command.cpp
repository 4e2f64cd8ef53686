// The main job until the closed-loop demo exists: evaluate the example swimmers shipped in
// examples/ and set them beside the anchor values of conventions.md they carry.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "evaluation_output.hpp"
#include "swimbench/bench/commands.hpp"

namespace swimbench::bench {

using nlohmann::json;
using namespace swimbench::optimizer;
namespace fs = std::filesystem;

namespace {
struct ExamplesArgs {
  std::string dir = SWIMBENCH_EXAMPLES_DIR;
  int segments = 1000;
  bool json = false;
};

std::string cell(double v, const char* f = "%9.4f") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
}  // namespace

void add_examples_command(CLI::App& app, int& status) {
  auto args = std::make_shared<ExamplesArgs>();
  auto* cmd =
      app.add_subcommand("examples", "Evaluate the example swimmers against the anchor values");
  cmd->add_option("--dir", args->dir, "folder of example gait files");
  cmd->add_option("--segments", args->segments, "body segments N")->check(CLI::Range(2, 100000));
  cmd->add_flag("--json", args->json, "print a JSON array instead of the table");
  cmd->callback([args, &status] {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(args->dir, ec))
      if (entry.path().extension() == ".json") files.push_back(entry.path());
    if (ec || files.empty()) {
      std::cerr << "swimbench examples: " << args->dir << ": no example gait files found\n";
      status = 2;
      return;
    }
    std::sort(files.begin(), files.end());
    json rows = json::array();
    if (!args->json) {
      std::printf("Example swimmers, N = %d segments (anchors: docs/conventions.md)\n\n",
                  args->segments);
      std::printf("%-26s %-4s %9s %9s %9s %9s %9s | %9s %9s %9s %8s\n", "swimmer", "Re", "x", "y",
                  "theta", "S", "eta", "anchor|d|", "anchor S", "anchor eta", "max dev");
    }
    for (const auto& path : files) {
      GaitFile file;
      json raw;
      try {
        file = read_gait_file(path);
        std::ifstream in(path);
        raw = json::parse(in);
      } catch (const std::exception& e) {
        std::cerr << "swimbench examples: " << e.what() << "\n";
        status = 2;
        return;
      }
      const SwimmerModel model(file.modes, file.fluid, args->segments);
      const Evaluation e = evaluate(model, file.make_gait());
      const std::string name = path.stem().string();
      json row = evaluation_json(e, file.fluid, EvaluationOptions{});
      row["name"] = name;
      double dev = 0.0;
      std::string ad = "", as = "", ae = "";
      if (raw.contains("anchor")) {
        const json& a = raw["anchor"];
        row["anchor"] = a;
        if (a.contains("abs_displacement")) {
          const double d = std::hypot(e.displacement.x(), e.displacement.y());
          dev = std::max(dev, std::abs(d / a["abs_displacement"].get<double>() - 1.0));
          ad = cell(a["abs_displacement"].get<double>());
        }
        if (a.contains("abs_x")) {
          dev = std::max(dev,
                         std::abs(std::abs(e.displacement.x()) / a["abs_x"].get<double>() - 1.0));
          ad = cell(a["abs_x"].get<double>());
        }
        if (a.contains("cost")) {
          dev = std::max(dev, std::abs(e.cost / a["cost"].get<double>() - 1.0));
          as = cell(a["cost"].get<double>());
        }
        if (a.contains("efficiency")) {
          dev = std::max(dev, std::abs(e.efficiency / a["efficiency"].get<double>() - 1.0));
          ae = cell(a["efficiency"].get<double>());
        }
        row["max_relative_deviation"] = dev;
      }
      rows.push_back(row);
      if (!args->json) {
        std::printf("%-26s %-4s %9.4f %9.4f %9.4f %9.4f %9.4f | %9s %9s %9s %8s\n", name.c_str(),
                    file.fluid.name().c_str(), e.displacement.x(), e.displacement.y(),
                    e.displacement.theta(), e.cost, e.efficiency, ad.c_str(), as.c_str(),
                    ae.c_str(),
                    raw.contains("anchor") ? (cell(100.0 * dev, "%7.3f") + "%").c_str() : "");
      }
    }
    if (args->json) std::cout << rows.dump(2) << "\n";
    status = 0;
  });
}

}  // namespace swimbench::bench
