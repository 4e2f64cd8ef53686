#include "optimize_support.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "evaluation_output.hpp"

namespace swimbench::bench {

using nlohmann::json;
using namespace swimbench::optimizer;

int run_optimize(const OptimizeRequest& req, std::ostream& out, std::ostream& err,
                 OptimizationResult* result) {
  SwimmerKind kind;
  GaitFile start;
  try {
    check_algorithm(req.options.algorithm);
    kind = parse_swimmer(req.swimmer, req.control_points);
    if (!req.init.empty()) {
      start = start_from_init(kind, req.fluid, req.control_points, read_gait_file(req.init),
                              req.options.segments);
    } else {
      start = starting_design(kind, req.fluid, req.control_points, req.seed);
    }
  } catch (const GaitFileError& e) {
    err << "swimbench optimize: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "swimbench optimize: " << e.what() << "\n";
    return 2;
  }
  if (!req.out.empty()) {
    // Refuse an unwritable destination before spending minutes on the search.
    const auto dir = std::filesystem::absolute(req.out).parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec) || ::access(dir.c_str(), W_OK) != 0) {
      err << "swimbench optimize: " << req.out
          << ": cannot write there (directory missing or not writable)\n";
      return 2;
    }
  }
  OptimizationResult r;
  try {
    r = co_optimize(DesignVariables(start, free_modes(kind)), req.options);
    if (req.search_done) req.search_done();
  } catch (const std::invalid_argument& e) {
    if (req.search_done) req.search_done();
    err << "swimbench optimize: " << e.what() << "\n";
    return 2;
  }
  json doc = to_json(r.file);
  doc["result"] = result_json(r, req.swimmer);
  if (!req.out.empty()) {
    try {
      write_json_file(req.out, doc);
    } catch (const std::exception& e) {
      err << "swimbench optimize: " << e.what() << "\n";
      return 2;
    }
  }
  out << req.swimmer << " at " << req.fluid.name() << " Re: efficiency " << r.evaluation.efficiency
      << " (" << r.iterations << " iterations, " << r.evaluations << " objective evaluations, "
      << r.seconds << " s, " << r.termination << ")\n";
  if (req.out.empty()) out << doc.dump(2) << "\n";
  if (result) *result = r;
  return 0;
}

}  // namespace swimbench::bench
