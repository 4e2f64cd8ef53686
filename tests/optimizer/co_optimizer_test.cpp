// The co-optimisation: its gradient scheme, improvement, constraints and determinism.
#include <gtest/gtest.h>

#include "swimbench/optimizer/co_optimizer.hpp"
#include "swimbench/optimizer/self_collision.hpp"
#include "swimbench/optimizer/swimmer_catalog.hpp"
#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

// The gradient differentiates the displacement integrated on the schedule chosen at x. That
// schedule reproduces the adaptive result at x exactly, and its differences agree with
// differences of the adaptive integration run at a much tighter tolerance.
TEST(CoOptimizer, FrozenScheduleDifferencesMatchTightAdaptiveDifferences) {
  const auto kind = parse_swimmer("modes:2");
  const GaitFile start = starting_design(kind, low_re(), 10);
  const DesignVariables vars(start, free_modes(kind));
  const Eigen::VectorXd x = vars.initial();
  auto model_at = [&](const Eigen::VectorXd& xx) {
    const GaitFile f = vars.to_file(xx);
    return std::make_pair(SwimmerModel(f.modes, f.fluid, 60), f.make_gait());
  };
  const auto [m0, g0] = model_at(x);
  const auto base = exact_displacement(m0, g0, 1e-9);
  // Equal up to the rounding of step lengths recovered from step end times.
  EXPECT_NEAR(displacement_on_schedule(m0, g0, base.step_times).x(), base.displacement.x(), 1e-14);
  for (int k : {3, 14, 25}) {
    const double h = 1e-5;
    Eigen::VectorXd xp = x, xm = x;
    xp(k) += h;
    xm(k) -= h;
    const auto [mp, gp] = model_at(xp);
    const auto [mm, gm] = model_at(xm);
    const double frozen = (displacement_on_schedule(mp, gp, base.step_times).x() -
                           displacement_on_schedule(mm, gm, base.step_times).x()) /
                          (2 * h);
    const double tight = (exact_displacement(mp, gp, 1e-13).displacement.x() -
                          exact_displacement(mm, gm, 1e-13).displacement.x()) /
                         (2 * h);
    EXPECT_NEAR(frozen, tight, 1e-5 * std::max(1.0, std::abs(tight))) << "k=" << k;
    EXPECT_GT(std::abs(tight), 1e-6);
  }
}

OptimizeOptions quick(int max_evaluations) {
  OptimizeOptions o;
  o.segments = 40;
  o.max_evaluations = max_evaluations;
  return o;
}

TEST(CoOptimizer, ImprovesOnTheCircleAndReportsWhatEvaluateFinds) {
  const auto kind = parse_swimmer("three-link");
  const GaitFile start = starting_design(kind, low_re(), 10);
  const double before =
      evaluate(SwimmerModel(start.modes, start.fluid, 40), start.make_gait()).efficiency;
  const auto r = co_optimize(DesignVariables(start, free_modes(kind)), quick(60));
  EXPECT_GT(r.evaluation.efficiency, 1.05 * before);
  // Re-evaluated at evaluate's default tolerance: equal to within the integration error.
  const double again =
      evaluate(SwimmerModel(r.file.modes, r.file.fluid, 40), r.file.make_gait()).efficiency;
  EXPECT_NEAR(again, r.evaluation.efficiency, 1e-7 * again);
  EXPECT_GT(r.iterations, 0);
  EXPECT_FALSE(r.termination.empty());
}

// The paper's Lie-bracket search direction: the objective it climbs is still the exact
// efficiency (what evaluate finds for the result); it improves on the circle, and from the same
// start it does not end above the search with the exact gradient, which stops only where the
// exact efficiency stops improving.
TEST(CoOptimizer, LieBracketGradientClimbsTheExactEfficiency) {
  const auto kind = parse_swimmer("serpenoid");
  const GaitFile start = starting_design(kind, low_re(), 10);
  OptimizeOptions o = quick(40);
  o.gradient = GradientKind::kLieBracket;
  const auto bracket = co_optimize(DesignVariables(start, free_modes(kind)), o);
  o.gradient = GradientKind::kExact;
  const auto exact = co_optimize(DesignVariables(start, free_modes(kind)), o);
  const double again =
      evaluate(SwimmerModel(bracket.file.modes, bracket.file.fluid, 40), bracket.file.make_gait())
          .efficiency;
  EXPECT_NEAR(again, bracket.evaluation.efficiency, 1e-7 * again);
  EXPECT_NE(bracket.gradient.find("lie-bracket"), std::string::npos);
  const double before =
      evaluate(SwimmerModel(start.modes, start.fluid, 40), start.make_gait()).efficiency;
  EXPECT_GT(bracket.evaluation.efficiency, before);
  EXPECT_LE(bracket.evaluation.efficiency, exact.evaluation.efficiency * (1 + 1e-5));
  // The text forms, defined once, read back; anything else is refused naming the three.
  for (GradientKind k :
       {GradientKind::kExact, GradientKind::kLieBracket, GradientKind::kDifferences})
    EXPECT_EQ(parse_gradient_kind(describe(k)), k);
  try {
    parse_gradient_kind("bracket");
    ADD_FAILURE() << "accepted 'bracket'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lie-bracket"), std::string::npos) << e.what();
  }
}

// Turning is best done by coiling up: without the constraint the search folds the body onto
// itself; with it, the body keeps its clearance.
TEST(CoOptimizer, CollisionConstraintKeepsTheBodyClear) {
  const auto kind = parse_swimmer("serpenoid");
  const GaitFile start = starting_design(kind, low_re(), 10);
  auto o = quick(60);
  o.direction = Direction::Theta;
  o.clearance = 0.0;
  const auto free = co_optimize(DesignVariables(start, free_modes(kind)), o);
  ASSERT_LT(free.min_distance, 0.02);
  o.clearance = 0.02;
  const auto held = co_optimize(DesignVariables(start, free_modes(kind)), o);
  EXPECT_GE(held.min_distance, 0.02 - 1e-3);
  EXPECT_GT(held.evaluation.efficiency, 0.0);
}

TEST(CoOptimizer, CoOptimisedModesKeepTheirScale) {
  const auto kind = parse_swimmer("modes:2");
  const GaitFile start = starting_design(kind, low_re(), 10);
  const auto r = co_optimize(DesignVariables(start, free_modes(kind)), quick(25));
  for (const auto& mode : r.file.modes) {
    double sum = 0.0;
    for (double v : mode.control_points()) sum += v * v;
    EXPECT_NEAR(sum / static_cast<double>(mode.control_points().size()), 1.0, 1e-6);
  }
}

TEST(CoOptimizer, SameInputsGiveTheSameResult) {
  const auto kind = parse_swimmer("serpenoid");
  const GaitFile start = starting_design(kind, high_re(), 10);
  const auto a = co_optimize(DesignVariables(start, free_modes(kind)), quick(15));
  const auto b = co_optimize(DesignVariables(start, free_modes(kind)), quick(15));
  EXPECT_EQ(a.file.gait, b.file.gait);
  EXPECT_EQ(a.evaluation.efficiency, b.evaluation.efficiency);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(CoOptimizer, RejectsUnknownAlgorithmsAndMisfitSeeds) {
  EXPECT_THROW(check_algorithm("nelder-mead"), std::invalid_argument);
  EXPECT_NO_THROW(check_algorithm("mma"));
  EXPECT_THROW(parse_swimmer("modes:0"), std::invalid_argument);
  EXPECT_THROW(parse_swimmer("four-link"), std::invalid_argument);
  const GaitFile three = starting_design(parse_swimmer("modes:3"), low_re(), 10);
  EXPECT_THROW(starting_design(parse_swimmer("modes:2"), low_re(), 10, three),
               std::invalid_argument);
  EXPECT_THROW(check_fits(parse_swimmer("three-link"), three), std::invalid_argument);
}

// Seeding the flexible swimmer from a two-mode design reproduces its curvature field at the
// gait's control times exactly (the unit modes span the natural splines on the same knots).
TEST(CoOptimizer, FlexibleSeedCarriesTheTwoModeCurvatureField) {
  const GaitFile two = starting_design(parse_swimmer("modes:2"), low_re(), 10);
  const GaitFile flex = starting_design(parse_swimmer("flexible"), low_re(), 10, two);
  const Gait g2 = two.make_gait(), gf = flex.make_gait();
  for (double t : {0.0, 0.3, 0.7}) {
    const Eigen::VectorXd b2 = g2.shape(t), bf = gf.shape(t);
    for (double s : {0.05, 0.5, 0.93}) {
      double k2 = 0.0, kf = 0.0;
      for (int i = 0; i < 2; ++i) k2 += two.modes[i].curvature(s) * b2(i);
      for (int i = 0; i < 10; ++i) kf += flex.modes[i].curvature(s) * bf(i);
      EXPECT_NEAR(kf, k2, 1e-9) << "s=" << s << " t=" << t;
    }
  }
}

}  // namespace
}  // namespace swimbench::optimizer
