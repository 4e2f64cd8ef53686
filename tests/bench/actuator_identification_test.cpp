// Identification of the fluid against the design's own model of the displacement, and the command
// planner against the envelope and the lag it must undo (the actuators' response is tested in
// frequency_response_test.cpp).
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
