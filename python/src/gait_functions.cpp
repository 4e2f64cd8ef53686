// Gait files, the evaluation and its exact gradient, and the curvature field: what
// `swimbench evaluate --json` and the gait file format give, as Python calls.
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "module_parts.hpp"
#include "py_json.hpp"
#include "swimbench/optimizer/curvature_field.hpp"
#include "swimbench/optimizer/efficiency_gradient.hpp"
#include "swimbench/optimizer/result_json.hpp"

namespace swimbench::python {

namespace py = pybind11;
using namespace swimbench::optimizer;

GaitFile gait_of(py::handle gait) {
  if (py::isinstance<py::str>(gait) || py::hasattr(gait, "__fspath__"))
    return read_gait_file(py::module_::import("os").attr("fspath")(gait).cast<std::string>());
  return parse_gait_json(to_json(gait, "gait"), "the gait dict");
}

py::dict gait_dict(const GaitFile& file) {
  py::dict out = from_json(optimizer::to_json(file));
  std::size_t points = file.gait.empty() ? 0 : file.gait.front().size();
  bool rectangular = true;
  for (const auto& row : file.gait) rectangular = rectangular && row.size() == points;
  if (rectangular) {
    py::array_t<double> rows(
        {static_cast<py::ssize_t>(file.gait.size()), static_cast<py::ssize_t>(points)});
    for (std::size_t i = 0; i < file.gait.size(); ++i)
      for (std::size_t j = 0; j < points; ++j)
        rows.mutable_at(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = file.gait[i][j];
    out["gait"] = rows;
  }
  return out;
}

void check_range(const char* name, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return;
  std::ostringstream msg;
  msg << name << ": expected a value in [" << lo << ", " << hi << "], got " << value;
  throw py::value_error(msg.str());
}

py::array_t<double> to_array(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_at(i) = v(i);
  return a;
}

py::array_t<double> to_array(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) a.mutable_at(i, j) = m(i, j);
  return a;
}

namespace {
struct Settings {
  int segments, time_samples;
  double tolerance;
  Direction direction;
};

Settings settings(int segments, const std::string& direction, int time_samples, double tolerance) {
  check_range("segments", segments, 2, 100000);
  check_range("time_samples", time_samples, 4, 100000);
  check_range("tolerance", tolerance, 1e-14, 1e-2);
  return {segments, time_samples, tolerance, parse_direction(direction)};
}

py::dict evaluate_gait(py::handle gait, int segments, const std::string& direction,
                       int time_samples, double tolerance) {
  const Settings s = settings(segments, direction, time_samples, tolerance);
  const GaitFile file = gait_of(gait);
  EvaluationOptions options;
  options.time_samples = s.time_samples;
  options.tolerance = s.tolerance;
  options.direction = s.direction;
  Evaluation e;
  {
    py::gil_scoped_release free;
    e = evaluate(SwimmerModel(file.modes, file.fluid, s.segments), file.make_gait(), options);
  }
  return from_json(evaluation_json(e, file.fluid, options));
}

py::dict layout(const DesignVariables& vars, const GaitFile& file) {
  py::list design, rows;
  for (std::size_t i = 0; i < file.modes.size(); ++i) {
    const int k = static_cast<int>(i);
    if (vars.mode_length(k) > 0)
      design.append(py::dict(py::arg("mode") = k, py::arg("offset") = vars.mode_offset(k),
                             py::arg("length") = vars.mode_length(k)));
    rows.append(py::dict(py::arg("mode") = k, py::arg("offset") = vars.gait_offset(k),
                         py::arg("length") = file.gait[i].size()));
  }
  return py::dict(py::arg("design") = design, py::arg("gait") = rows);
}

// d(|c| / S) = sign(c) dc / S - |c| dS / S^2, c the displacement along the direction.
py::dict gradient_of(py::handle gait, int segments, const std::string& direction, int time_samples,
                     double tolerance, bool design) {
  const Settings s = settings(segments, direction, time_samples, tolerance);
  const GaitFile file = gait_of(gait);
  std::vector<bool> free(file.modes.size());
  for (std::size_t i = 0; i < free.size(); ++i)
    free[i] = design && file.modes[i].type() == ModeType::Spline;
  const DesignVariables vars(file, free);
  const Eigen::VectorXd x = vars.initial();
  PartsGradient p;
  {
    py::gil_scoped_release released;
    require_body_shapes(SwimmerModel(file.modes, file.fluid, s.segments), file.make_gait());
    p = parts_gradient(vars, x, GradientOptions{s.segments, s.time_samples, s.tolerance});
  }
  const int row = s.direction == Direction::X ? 0 : s.direction == Direction::Y ? 1 : 2;
  const double c = component(p.displacement, s.direction), S = p.cost;
  // evaluate() calls a still gait's efficiency 0; its gradient has no value there.
  if (!(S > 0.0))
    throw py::value_error(
        "gait: the body never changes shape (cost 0), so the efficiency has "
        "no gradient there");
  const Eigen::VectorXd d_eff =
      (c < 0 ? -1.0 : 1.0) / S * p.displacement_gradient.row(row).transpose() -
      std::abs(c) / (S * S) * p.cost_gradient.transpose();
  py::dict out;
  out["x"] = to_array(x);
  out["layout"] = layout(vars, file);
  out["efficiency"] = std::abs(c) / S;
  out["cost"] = S;
  out["displacement"] =
      py::dict(py::arg("x") = p.displacement.x(), py::arg("y") = p.displacement.y(),
               py::arg("theta") = p.displacement.theta());
  out["d_efficiency"] = to_array(d_eff);
  out["d_displacement"] = to_array(Eigen::MatrixXd(p.displacement_gradient));
  out["d_cost"] = to_array(Eigen::VectorXd(p.cost_gradient.transpose()));
  return out;
}
}  // namespace

void add_gait_functions(py::module_& m) {
  m.def(
      "load_gait", [](py::handle path) { return gait_dict(gait_of(path)); }, py::arg("path"),
      "Read a gait file (swimbench.gait/1): a dict, its control points as a (modes x points) "
      "array.");
  m.def(
      "write_gait",
      [](py::handle path, py::handle gait) {
        const GaitFile file = gait_of(gait);
        write_json_file(py::module_::import("os").attr("fspath")(path).cast<std::string>(),
                        optimizer::to_json(file));
      },
      py::arg("path"), py::arg("gait"),
      "Check a gait (a dict or a path) and write it as a gait file, atomically.");
  m.def("evaluate", &evaluate_gait, py::arg("gait"), py::kw_only(), py::arg("segments") = 100,
        py::arg("direction") = "x", py::arg("time_samples") = 100, py::arg("tolerance") = 1e-9,
        "One cycle of a gait (a dict or a path): what `swimbench evaluate --json` prints.");
  m.def("gradient", &gradient_of, py::arg("gait"), py::kw_only(), py::arg("segments") = 100,
        py::arg("direction") = "x", py::arg("time_samples") = 100, py::arg("tolerance") = 1e-9,
        py::arg("design") = true,
        "The exact gradient of efficiency, displacement and cost over the decision variables "
        "x (the spline modes' control points when design is true, then every gait row's).");
  m.def(
      "curvature_field",
      [](py::handle gait, int ns, int nt) {
        check_range("ns", ns, 2, 10000);
        check_range("nt", nt, 1, 10000);
        return to_array(curvature_field(gait_of(gait), ns, nt));
      },
      py::arg("gait"), py::kw_only(), py::arg("ns") = 50, py::arg("nt") = 50,
      "kappa(s, t) in 1/L: rows t_k = k / nt, columns s_j = j / (ns - 1).");
}

}  // namespace swimbench::python
