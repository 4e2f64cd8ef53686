#include "swimbench/bench/trial/command_planner.hpp"

#include <algorithm>
#include <cmath>

#include "swimbench/bench/plant/actuator_map.hpp"
#include "swimbench/bench/trial/actuator_identification.hpp"
#include "swimbench/optimizer/co_optimizer.hpp"
#include "swimbench/optimizer/evaluation.hpp"

namespace swimbench::bench {

namespace opt = swimbench::optimizer;

Eigen::MatrixXd command_setpoints(const PlantSetup& plant, const opt::GaitFile& gait, int samples) {
  const int m = static_cast<int>(plant.plant.actuator_shapes.size());
  const ActuatorMap map(plant.plant.actuator_shapes, std::vector<double>(m, 1.0));
  const opt::Gait g = gait.make_gait();
  Eigen::MatrixXd u(samples, m);
  for (int k = 0; k < samples; ++k) {
    const std::vector<double> s =
        map.setpoints(gait.modes, g.shape(static_cast<double>(k) / samples));
    for (int i = 0; i < m; ++i) u(k, i) = s[static_cast<std::size_t>(i)];
  }
  return u;
}

opt::GaitFile setpoint_gait(const PlantSetup& plant, const Eigen::MatrixXd& u, int points,
                            const opt::FluidModel& fluid) {
  opt::GaitFile f;
  f.fluid = fluid;
  f.modes = plant.plant.actuator_shapes;
  for (Eigen::Index i = 0; i < u.cols(); ++i) {
    std::vector<double> row;
    for (int k = 0; k < points; ++k) row.push_back(u(k * u.rows() / points, i));
    f.gait.push_back(row);
  }
  return f;
}

double predicted_efficiency(const ActuatorFluidModel& model, const Eigen::MatrixXd& u,
                            const PlannerOptions& o) {
  const Eigen::MatrixXd x = lagged_response(u, model.time_constant, o.period_s);
  opt::GaitFile f;
  f.fluid = model.fluid;
  f.modes = model.realised;
  const int points = 40;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    std::vector<double> row;
    for (int k = 0; k < points; ++k) row.push_back(x(k * x.rows() / points, i));
    f.gait.push_back(row);
  }
  const opt::SwimmerModel sm(f.modes, f.fluid, o.segments);
  return opt::evaluate(sm, f.make_gait()).efficiency;
}

ActuatorFluidModel plant_truth(const PlantSetup& plant) {
  ActuatorFluidModel m;
  m.fluid = plant.plant.fluid;
  m.time_constant = plant.plant.actuators.front().time_constant;
  for (std::size_t i = 0; i < plant.plant.actuator_shapes.size(); ++i) {
    std::vector<double> c = plant.plant.actuator_shapes[i].control_points();
    for (double& v : c) v *= plant.plant.actuators[i].gain;
    m.realised.push_back(opt::ShapeMode::spline(c));
  }
  return m;
}

CommandPlan plan_commands(const ActuatorFluidModel& model, const opt::Design& command_shapes,
                          const Eigen::MatrixXd& start, const PlannerOptions& o) {
  const Eigen::Index m = start.cols();
  const Eigen::MatrixXd x0 = lagged_response(start, model.time_constant, o.period_s);
  opt::GaitFile realised;
  realised.fluid = model.fluid;
  realised.modes = model.realised;
  for (Eigen::Index i = 0; i < m; ++i) {
    std::vector<double> row;
    for (int k = 0; k < o.control_points; ++k)
      row.push_back(x0(k * x0.rows() / o.control_points, i));
    realised.gait.push_back(row);
  }
  opt::OptimizeOptions oo;
  oo.segments = o.segments;
  oo.threads = 1;  // deterministic: a resumed experiment plans exactly what the killed one did
  oo.max_evaluations = o.max_evaluations;
  // Keep the states inside what the envelope reaches once the lag is undone (its fundamental
  // needs sqrt(1 + (2 pi tau / T)^2) more setpoint than state). The spline between control
  // points and the higher harmonics may still ask for more: then the bound shrinks by what the
  // setpoints overshoot and the search continues from where it was, so that the final scaling
  // into the envelope is small and the plan stays close to the bounded optimum.
  oo.gait_bound =
      o.limit / std::sqrt(1.0 + std::pow(2 * M_PI * model.time_constant / o.period_s, 2));
  const int fine = 400;
  auto setpoints_of = [&](const opt::GaitFile& f) {
    const opt::Gait g = f.make_gait();
    Eigen::MatrixXd u(fine, m);
    std::vector<double> b(static_cast<std::size_t>(m)), bd(static_cast<std::size_t>(m));
    for (int k = 0; k < fine; ++k) {
      g.sample(static_cast<double>(k) / fine, b.data(), bd.data());
      for (Eigen::Index i = 0; i < m; ++i)
        u(k, i) = b[static_cast<std::size_t>(i)] +
                  model.time_constant / o.period_s * bd[static_cast<std::size_t>(i)];
    }
    return u;
  };
  CommandPlan plan;
  opt::OptimizationResult r;
  Eigen::MatrixXd u;
  for (int pass = 0; pass < 4; ++pass) {
    r = opt::co_optimize(opt::DesignVariables(realised, std::vector<bool>(m, false)), oo);
    plan.evaluations += r.evaluations;
    u = setpoints_of(r.file);
    const double over = u.cwiseAbs().maxCoeff() / o.limit;
    if (over < 1.02) break;
    oo.gait_bound /= over;
    realised = r.file;
  }
  plan.termination = r.termination;
  const double peak = u.cwiseAbs().maxCoeff();
  plan.envelope_scale = peak > o.limit ? o.limit / peak : 1.0;
  u *= plan.envelope_scale;
  plan.realised = r.file;
  for (auto& row : plan.realised.gait)
    for (double& v : row) v *= plan.envelope_scale;
  const opt::SwimmerModel sm(plan.realised.modes, plan.realised.fluid, o.segments);
  plan.predicted_efficiency = opt::evaluate(sm, plan.realised.make_gait()).efficiency;
  plan.command.fluid = model.fluid;
  plan.command.modes = command_shapes;
  for (Eigen::Index i = 0; i < m; ++i) {
    std::vector<double> row;
    for (int k = 0; k < o.command_points; ++k) row.push_back(u(k * fine / o.command_points, i));
    plan.command.gait.push_back(row);
  }
  return plan;
}

CommandPlan plant_optimum(const PlantSetup& plant, const Eigen::MatrixXd& start, double sign,
                          const PlannerOptions& o) {
  const ActuatorFluidModel truth = plant_truth(plant);
  const Eigen::Index n = start.rows(), m = start.cols();
  std::vector<Eigen::MatrixXd> starts;
  if (start.cwiseAbs().maxCoeff() > 1e-6) starts.push_back(start);
  for (double way : {1.0, -1.0}) {
    Eigen::MatrixXd w(n, m);
    for (Eigen::Index k = 0; k < n; ++k)
      for (Eigen::Index i = 0; i < m; ++i)
        w(k, i) = 0.5 * std::sin(2 * M_PI *
                                 (static_cast<double>(k) / static_cast<double>(n) +
                                  way * static_cast<double>(i) / static_cast<double>(m)));
    starts.push_back(w);
  }
  CommandPlan best;
  bool have = false;
  for (const auto& s : starts) {
    CommandPlan p = plan_commands(truth, plant.plant.actuator_shapes, s, o);
    if (!have || sign * p.predicted_efficiency > sign * best.predicted_efficiency) {
      best = std::move(p);
      have = true;
    }
  }
  return best;
}

}  // namespace swimbench::bench
