// The efficiency gradient against central differences of the same objective (displacement
// integrated to 1e-12), for joint, fourier, co-optimised spline and unit modes, at both Re.
#include <gtest/gtest.h>

#include "swimbench/optimizer/displacement_gradient_field.hpp"
#include "swimbench/optimizer/efficiency_gradient.hpp"
#include "swimbench/optimizer/self_collision.hpp"
#include "swimbench/optimizer/swimmer_catalog.hpp"
#include "test_swimmers.hpp"

namespace swimbench::optimizer {
namespace {
using namespace testing;

double efficiency_at(const DesignVariables& vars, const Eigen::VectorXd& x, int segments) {
  const GaitFile f = vars.to_file(x);
  const SwimmerModel model(f.modes, f.fluid, segments);
  const Gait g = f.make_gait();
  return exact_displacement(model, g, 1e-12).displacement.x() / gait_cost(model, g, 100);
}

void check(const std::string& swimmer, const FluidModel& fluid, int segments,
           std::vector<int> which) {
  const auto kind = parse_swimmer(swimmer);
  const DesignVariables vars(starting_design(kind, fluid, 10), free_modes(kind));
  Eigen::VectorXd x = vars.initial();
  for (int k = 0; k < x.size(); ++k) x(k) += 0.05 * std::sin(1.7 * k);  // off the symmetric circle
  GradientOptions o;
  o.segments = segments;
  o.tolerance = 1e-12;
  const PartsGradient g = parts_gradient(vars, x, o);
  const Eigen::RowVectorXd exact = g.displacement_gradient.row(0) / g.cost -
                                   g.displacement.x() / (g.cost * g.cost) * g.cost_gradient;
  const double scale = exact.cwiseAbs().maxCoeff();
  if (which.empty())
    for (int k = 0; k < x.size(); ++k) which.push_back(k);
  for (int k : which) {
    const double h = 1e-5;
    Eigen::VectorXd xp = x, xm = x;
    xp(k) += h;
    xm(k) -= h;
    const double fd =
        (efficiency_at(vars, xp, segments) - efficiency_at(vars, xm, segments)) / (2 * h);
    EXPECT_NEAR(exact(k), fd, 1e-5 * scale) << swimmer << " " << fluid.name() << " variable " << k;
  }
}

TEST(Gradient, ThreeLinkJoints) {
  check("three-link", low_re(), 30, {});
  check("three-link", high_re(), 30, {});
}
TEST(Gradient, SerpenoidFourierModes) {
  check("serpenoid", low_re(), 40, {});
  check("serpenoid", high_re(), 40, {});
}
TEST(Gradient, CoOptimisedSplineModes) {
  check("modes:2", low_re(), 40, {0, 4, 9, 13, 20, 31});  // mode and gait control points
  check("modes:2", high_re(), 40, {1, 12, 20, 25, 33, 39});
}
TEST(Gradient, FlexibleUnitModes) {
  check("flexible", low_re(), 30, {0, 33, 57, 99});
  check("flexible", high_re(), 30, {0, 33, 57, 99});
}

// The high-Re cost alone, exact for gait and mode variables alike (the metric's second
// derivatives from the reverse pass on dual numbers), against central differences of the cost
// with the step where their own error is smallest (2e-5: about 1e-9 of the largest entry; at
// 1e-5 roundoff and at 1e-4 truncation each make it 5 to 10 times larger).
TEST(Gradient, HighReCostOfTheGait) {
  for (const char* swimmer : {"serpenoid", "modes:3"}) {
    const auto kind = parse_swimmer(swimmer);
    const DesignVariables vars(starting_design(kind, high_re(), 10), free_modes(kind));
    Eigen::VectorXd x = vars.initial();
    for (int k = 0; k < x.size(); ++k) x(k) += 0.05 * std::cos(1.3 * k);
    GradientOptions o;
    o.segments = 30;
    const PartsGradient g = parts_gradient(vars, x, o);
    auto cost = [&](const Eigen::VectorXd& y) {
      const GaitFile f = vars.to_file(y);
      return gait_cost(SwimmerModel(f.modes, f.fluid, 30), f.make_gait(), o.time_samples);
    };
    EXPECT_NEAR(g.cost, cost(x), 1e-12 * cost(x));
    const double scale = g.cost_gradient.cwiseAbs().maxCoeff();
    for (int k = 0; k < x.size(); k += 3) {
      const double h = 2e-5;
      Eigen::VectorXd xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      EXPECT_NEAR(g.cost_gradient(k), (cost(xp) - cost(xm)) / (2 * h), 5e-9 * scale)
          << swimmer << " variable " << k;
    }
  }
}

// The field G(s, t) of Fig. 3 integrated against a curvature change gives the displacement's
// change: for a gait control point the change is kappa_i(s) B_j(t), for a mode control point
// b_i(t) phi_p(s). Compared with the exact gradient, whose formula differs (mode directions,
// no integration by parts, Gauss points in time). The field samples the connection at the nodes,
// which the model integrates piecewise linearly, so the two agree to first order in 1/N: at
// N = 100 to about 0.5 % of the largest column (seen: 0.1 % for gait points, 0.46 % for mode
// points; not refined further, the field is for reading, the search uses the exact gradient).
TEST(Gradient, DisplacementGradientFieldIntegratesToTheGradient) {
  const auto kind = parse_swimmer("modes:2");
  const DesignVariables vars(starting_design(kind, low_re(), 10), free_modes(kind));
  Eigen::VectorXd x = vars.initial();
  for (int k = 0; k < x.size(); ++k) x(k) += 0.05 * std::sin(1.7 * k);
  const GaitFile f = vars.to_file(x);
  const int segments = 100;
  const SwimmerModel model(f.modes, f.fluid, segments);
  const Gait gait = f.make_gait();
  const auto field = displacement_gradient_field(model, gait, Direction::X, 100);
  GradientOptions o;
  o.segments = segments;
  o.tolerance = 1e-11;
  const PartsGradient g = parts_gradient(vars, x, o);
  const double scale = g.displacement_gradient.row(0).cwiseAbs().maxCoeff();
  const int nodes = model.node_count(), nt = static_cast<int>(field.t.size());
  std::vector<double> ds(nodes, 0.0);  // trapezoid weights on the nodes
  for (int n = 0; n + 1 < nodes; ++n) {
    const double h = field.s[n + 1] - field.s[n];
    ds[n] += h / 2;
    ds[n + 1] += h / 2;
  }
  auto integrate = [&](auto&& change) {
    double sum = 0.0;
    for (int q = 0; q < nt; ++q)
      for (int n = 0; n < nodes; ++n) sum += field.field(q, n) * change(q, n) * ds[n] / nt;
    return sum;
  };
  for (int i = 0; i < 2; ++i)
    for (int j : {0, 3, 7}) {
      std::vector<double> e(10, 0.0);
      e[j] = 1.0;
      const Gait basis({e});
      const double v = integrate([&](int q, int n) {
        return f.modes[i].curvature(field.s[n]) * basis.shape(field.t[q])(0);
      });
      EXPECT_NEAR(v, g.displacement_gradient(0, vars.gait_offset(i) + j), 1e-2 * scale)
          << "gait point " << i << "," << j;
      std::vector<double> p(10, 0.0);
      p[j] = 1.0;
      const ShapeMode phi = ShapeMode::spline(p);
      const double w = integrate(
          [&](int q, int n) { return gait.shape(field.t[q])(i) * phi.curvature(field.s[n]); });
      EXPECT_NEAR(w, g.displacement_gradient(0, vars.mode_offset(i) + j), 1e-2 * scale)
          << "mode point " << i << "," << j;
    }
}

// The self-collision aggregate's gradient against central differences of the aggregate, on
// gaits swung wide enough that the body nearly folds (so the smooth maximum has weight on
// several close pairs), for joint, spline and unit modes.
TEST(Gradient, SelfCollisionAggregate) {
  for (const char* swimmer : {"three-link", "modes:2", "flexible"}) {
    const auto kind = parse_swimmer(swimmer);
    const DesignVariables vars(starting_design(kind, low_re(), 10), free_modes(kind));
    Eigen::VectorXd x = vars.initial();
    for (int k = 0; k < x.size(); ++k) {
      const bool gait = k >= vars.gait_offset(0);
      x(k) = (gait ? 1.8 : 1.0) * x(k) + 0.05 * std::sin(1.7 * k);
    }
    SelfCollisionOptions co;
    co.clearance = 0.05;
    co.sharpness = 200.0;  // a softer maximum than the optimiser's, so many pairs take part
    const SelfCollisionGradient g = self_collision_gradient(vars, x, 40, co);
    auto aggregate = [&](const Eigen::VectorXd& y) {
      const GaitFile f = vars.to_file(y);
      return self_collision(SwimmerModel(f.modes, f.fluid, 40), f.make_gait(), co).aggregate;
    };
    EXPECT_NEAR(g.value.aggregate, aggregate(x), 1e-14);
    const double scale = g.gradient.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0) << swimmer;
    for (int k = 0; k < x.size(); k += (x.size() > 40 ? 7 : 1)) {
      const double h = 1e-6;
      Eigen::VectorXd xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      EXPECT_NEAR(g.gradient(k), (aggregate(xp) - aggregate(xm)) / (2 * h), 1e-5 * scale)
          << swimmer << " variable " << k;
    }
  }
}

}  // namespace
}  // namespace swimbench::optimizer
