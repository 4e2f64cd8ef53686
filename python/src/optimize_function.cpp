// The co-optimisation as `swimbench optimize` runs it, from the same options.
#include <pybind11/stl.h>

#include "module_parts.hpp"
#include "py_json.hpp"
#include "swimbench/optimizer/co_optimizer.hpp"
#include "swimbench/optimizer/result_json.hpp"
#include "swimbench/optimizer/swimmer_catalog.hpp"

namespace swimbench::python {

namespace py = pybind11;
using namespace swimbench::optimizer;

namespace {
struct OptimizeCall {
  std::string swimmer, re, direction, algorithm, gradient;
  py::object init;
  int control_points, segments, max_evaluations, threads;
  double clearance, drag_ratio, slenderness;
  bool straight;
};

FluidModel fluid_of(const OptimizeCall& c) {
  if (c.re != "low" && c.re != "high")
    throw py::value_error("re: expected \"low\" or \"high\", got \"" + c.re + "\"");
  check_range("drag_ratio", c.drag_ratio, 1e-9, 1e9);
  check_range("slenderness", c.slenderness, 1.0, 1e6);
  return {c.re == "high" ? Regime::High : Regime::Low, c.drag_ratio, c.slenderness};
}

OptimizeOptions options_of(const OptimizeCall& c) {
  check_range("segments", c.segments, 4, 10000);
  check_range("clearance", c.clearance, 0.0, 0.12);
  check_range("max_evaluations", c.max_evaluations, 1, 100000);
  check_range("threads", c.threads, 1, 64);
  check_algorithm(c.algorithm);
  OptimizeOptions o;
  o.direction = parse_direction(c.direction);
  o.algorithm = c.algorithm;
  o.gradient = parse_gradient_kind(c.gradient);
  o.segments = c.segments;
  o.clearance = c.clearance;
  o.straight = c.straight;
  o.max_evaluations = c.max_evaluations;
  o.threads = c.threads;
  return o;
}

py::dict optimize(const OptimizeCall& c) {
  check_range("control_points", c.control_points, 4, 40);
  const FluidModel fluid = fluid_of(c);
  const OptimizeOptions options = options_of(c);
  SwimmerKind kind;
  try {
    kind = parse_swimmer(c.swimmer, c.control_points);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("swimmer: ") + e.what());
  }
  const GaitFile start = c.init.is_none() ? starting_design(kind, fluid, c.control_points)
                                          : start_from_init(kind, fluid, c.control_points,
                                                            gait_of(c.init), options.segments);
  OptimizationResult r;
  {
    py::gil_scoped_release released;
    r = co_optimize(DesignVariables(start, free_modes(kind)), options);
  }
  py::dict out;
  out["gait"] = gait_dict(r.file);
  out["result"] = from_json(result_json(r, c.swimmer));
  return out;
}
}  // namespace

void add_optimize_function(py::module_& m) {
  m.def(
      "optimize",
      [](const std::string& swimmer, const std::string& re, py::object init,
         const std::string& direction, const std::string& algorithm, const std::string& gradient,
         int control_points, int segments, double clearance, bool straight, int max_evaluations,
         double drag_ratio, double slenderness, int threads) {
        return optimize({swimmer, re, direction, algorithm, gradient, std::move(init),
                         control_points, segments, max_evaluations, threads, clearance, drag_ratio,
                         slenderness, straight});
      },
      py::arg("swimmer"), py::kw_only(), py::arg("re") = "low", py::arg("init") = py::none(),
      py::arg("direction") = "x", py::arg("algorithm") = "slsqp", py::arg("gradient") = "exact",
      py::arg("control_points") = 10, py::arg("segments") = 100, py::arg("clearance") = 0.02,
      py::arg("straight") = false, py::arg("max_evaluations") = 400, py::arg("drag_ratio") = 2.0,
      py::arg("slenderness") = 100.0, py::arg("threads") = 2,
      "Co-optimise design and gait as `swimbench optimize` does: {'gait': the optimum as a "
      "gait dict, 'result': the optimised file's result object}.");
}

}  // namespace swimbench::python
