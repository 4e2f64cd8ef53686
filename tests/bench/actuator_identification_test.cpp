// Identification of the actuators and the fluid, against responses derived independently (the
// analytic first-order response to a sinusoid, the design's own model of the displacement), and
// the command planner against the envelope and the lag it must undo.
#include <gtest/gtest.h>

#include <cmath>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/actuator_identification.hpp"
#include "swimbench/bench/trial/command_planner.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {
namespace {

namespace opt = swimbench::optimizer;

// Bin means of a*sin(w t) through a first-order lag tau, in steady state, from the closed form
// x(t) = a / sqrt(1 + (w tau)^2) sin(w t - atan(w tau)) integrated over each bin.
Eigen::VectorXd analytic_bins(double a, int harmonic, double tau, double period, int bins) {
  const double w = 2 * M_PI * harmonic / period;
  const double g = a / std::sqrt(1 + w * w * tau * tau), ph = std::atan(w * tau);
  Eigen::VectorXd out(bins);
  for (int k = 0; k < bins; ++k) {
    const double t0 = period * k / bins, t1 = period * (k + 1) / bins;
    out(k) = g * (std::cos(w * t0 - ph) - std::cos(w * t1 - ph)) / (w * (t1 - t0));
  }
  return out;
}

TEST(ActuatorIdentification, RecoversTheLagAndEachShapeFromTheMeasuredField) {
  const int m = 3, bins = 20, points = 20;
  const double tau = 0.07, period = 1.0;
  Eigen::MatrixXd shapes(points, m);
  for (int j = 0; j < points; ++j) {
    const double s = static_cast<double>(j) / (points - 1);
    shapes(j, 0) = 8 * std::exp(-std::pow((s - 0.2) / 0.15, 2));
    shapes(j, 1) = 6 * std::cos(2 * M_PI * s);
    shapes(j, 2) = -5 + 4 * s;
  }
  const Eigen::MatrixXd u = identification_setpoints(m, 2000, 0.6, 8.0, period);
  Eigen::MatrixXd field = Eigen::MatrixXd::Zero(bins, points);
  for (int i = 0; i < m; ++i) {
    const double a = u.col(i).cwiseAbs().maxCoeff();
    field += analytic_bins(a, i + 1, tau, period, bins) * shapes.col(i).transpose();
  }
  const IdentifiedActuators id = identify_actuators({{field, u}}, period);
  // The fit holds each setpoint over its sample (as a controller does): half a sample of delay.
  EXPECT_NEAR(id.time_constant, tau, 0.002);
  EXPECT_LT((id.shapes - shapes).cwiseAbs().maxCoeff(), 0.02 * shapes.cwiseAbs().maxCoeff());
  EXPECT_LT(id.residual_rms, 0.01 * id.field_rms);
}

TEST(ActuatorIdentification, RefusesSetpointsThatDoNotTellTheActuatorsApart) {
  Eigen::MatrixXd u(1000, 2);
  for (int k = 0; k < 1000; ++k) u(k, 0) = u(k, 1) = 0.5 * std::sin(2 * M_PI * k / 1000.0);
  const Eigen::MatrixXd field = Eigen::MatrixXd::Random(20, 20);
  EXPECT_THROW(identify_actuators({{field, u}}, 1.0), IdentificationError);
  EXPECT_THROW(identify_actuators({}, 1.0), IdentificationError);
  Eigen::MatrixXd bad = field;
  bad(3, 4) = std::nan("");
  Eigen::MatrixXd u2 = identification_setpoints(2, 1000, 0.6, 8.0, 1.0);
  EXPECT_THROW(identify_actuators({{bad, u2}}, 1.0), IdentificationError);
}

TEST(DragRatioIdentification, FindsTheRatioTheBodySwamIn) {
  // The "robot": the serpenoid example swimming in water of drag ratio 1.6, its displacement from
  // the design's own model; the identification sees only the curvature field on a 20 x 20 grid.
  const opt::GaitFile f =
      opt::read_gait_file(std::string(SWIMBENCH_EXAMPLES_DIR) + "/serpenoid_low_re_a6.5.json");
  const opt::FluidModel water{opt::Regime::Low, 1.6, 100};
  const double moved =
      opt::evaluate(opt::SwimmerModel(f.modes, water, 100), f.make_gait()).displacement.x();
  const opt::Gait g = f.make_gait();
  Eigen::MatrixXd field(20, 20);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd b = g.shape(k / 20.0);
    for (int j = 0; j < 20; ++j) {
      field(k, j) = 0.0;
      for (std::size_t i = 0; i < f.modes.size(); ++i)
        field(k, j) += f.modes[i].curvature(j / 19.0) * b(static_cast<Eigen::Index>(i));
    }
  }
  const double ratio = identify_drag_ratio(field, moved, {opt::Regime::Low, 2.0, 100});
  EXPECT_NEAR(ratio, 1.6, 0.03);
  // A displacement no drag ratio makes is refused, not clamped.
  EXPECT_THROW(identify_drag_ratio(field, 5.0, {opt::Regime::Low, 2.0, 100}), IdentificationError);
  EXPECT_THROW(identify_drag_ratio(field, moved, {opt::Regime::High, 2.0, 100}),
               IdentificationError);
}

TEST(CommandPlanner, StaysInTheEnvelopeAndItsSetpointsLagIntoThePlannedStates) {
  const PlantSetup plant =
      read_plant_config(std::string(SWIMBENCH_EXAMPLES_DIR) + "/mismatch-plant.yaml");
  const ActuatorFluidModel truth = plant_truth(plant);
  const opt::GaitFile start_file =
      opt::read_gait_file(std::string(SWIMBENCH_EXAMPLES_DIR) + "/two_mode_low_re.json");
  const Eigen::MatrixXd start =
      command_setpoints(plant, start_file, 1000).cwiseMax(-1.0).cwiseMin(1.0);
  PlannerOptions po;
  const CommandPlan plan = plan_commands(truth, plant.plant.actuator_shapes, start, po);
  for (const auto& row : plan.command.gait)
    for (double v : row) EXPECT_LE(std::abs(v), po.limit + 1e-12);
  // Through the plant's lag, the commanded setpoints become the planned states.
  const Eigen::MatrixXd sent = command_setpoints(plant, plan.command, 1000);
  EXPECT_LE(sent.cwiseAbs().maxCoeff(), po.limit + 0.01);
  const Eigen::MatrixXd x = lagged_response(sent, truth.time_constant, po.period_s);
  const opt::Gait planned = plan.realised.make_gait();
  double worst = 0.0, peak = 0.0;
  for (int k = 0; k < 1000; k += 10) {
    const Eigen::VectorXd b = planned.shape(k / 1000.0);
    worst = std::max(worst, (x.row(k).transpose() - b).cwiseAbs().maxCoeff());
    peak = std::max(peak, b.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 0.05 * peak);
  // Better on the plant's truth than what the model's optimum makes of it.
  opt::GaitFile naive;
  naive.fluid = truth.fluid;
  naive.modes = truth.realised;
  const Eigen::MatrixXd xs = lagged_response(start, truth.time_constant, 1.0);
  for (int i = 0; i < xs.cols(); ++i) {
    std::vector<double> row;
    for (int k = 0; k < 40; ++k) row.push_back(xs(k * 25, i));
    naive.gait.push_back(row);
  }
  const double before =
      opt::evaluate(opt::SwimmerModel(naive.modes, naive.fluid, 60), naive.make_gait()).efficiency;
  EXPECT_GT(plan.predicted_efficiency, 1.2 * before);
}

}  // namespace
}  // namespace swimbench::bench
