#include "swimbench/optimizer/efficiency_gradient.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <map>

#include "gauss_legendre.hpp"

namespace swimbench::optimizer {

namespace {

// The periodic cardinal splines of a row of n control points: B_j(t) and its rate.
class GaitBasis {
 public:
  PeriodicCubicSpline::Sample at(int n, int j, double t) {
    auto& row = splines_[n];
    if (row.empty())
      for (int k = 0; k < n; ++k) {
        std::vector<double> e(n, 0.0);
        e[k] = 1.0;
        row.emplace_back(e);
      }
    return row[j].sample(t);
  }

 private:
  std::map<int, std::vector<PeriodicCubicSpline>> splines_;
};

// The directions of every free mode control point: (mode, point, direction).
struct ModePoint {
  int mode, point, index;
  ShapeMode basis;
};

std::vector<ModePoint> mode_points(const DesignVariables& vars) {
  std::vector<ModePoint> out;
  for (int i = 0; i < static_cast<int>(vars.start().modes.size()); ++i)
    for (int j = 0; j < vars.mode_length(i); ++j) {
      std::vector<double> e(vars.mode_length(i), 0.0);
      e[j] = 1.0;
      out.push_back({i, j, vars.mode_offset(i) + j, ShapeMode::spline(e)});
    }
  return out;
}

}  // namespace

PartsGradient parts_gradient(const DesignVariables& vars, const Eigen::VectorXd& x,
                             const GradientOptions& o) {
  const GaitFile f = vars.to_file(x);
  const SwimmerModel model(f.modes, f.fluid, o.segments);
  const Gait gait = f.make_gait();
  const int m = model.mode_count(), n = vars.size();
  const auto points = mode_points(vars);
  GaitBasis basis;
  PartsGradient out;
  out.displacement_gradient = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
  out.cost_gradient = Eigen::RowVectorXd::Zero(n);

  // Every direction at a shape b: along each b_i, then along each free mode control point.
  auto directions = [&](const Eigen::VectorXd& b) {
    std::vector<ShapeDirection> dirs;
    for (int i = 0; i < m; ++i) dirs.push_back(model.shape_direction(i));
    for (const auto& p : points)
      dirs.push_back(model.mode_direction(
          b, p.mode, [&](double s, bool after) { return p.basis.tangent_angle(s, after); }));
    return dirs;
  };

  // Displacement: poses at Gauss points of every knot interval.
  std::vector<double> gx, gw, times, weights;
  detail::gauss_legendre(o.gauss_points, gx, gw);
  const auto knots = gait.breakpoints();
  for (std::size_t k = 0; k + 1 < knots.size(); ++k)
    for (int q = 0; q < o.gauss_points; ++q) {
      times.push_back(knots[k] + gx[q] * (knots[k + 1] - knots[k]));
      weights.push_back(gw[q] * (knots[k + 1] - knots[k]));
    }
  std::vector<SE2> poses;
  const auto integration = exact_displacement(model, gait, o.tolerance, times, poses);
  out.displacement = integration.displacement;
  out.step_times = integration.step_times;
  const SE2 g1 = out.displacement, g1_inv = g1.inverse();
  Eigen::Matrix3d to_coordinates =
      Eigen::Matrix3d::Identity();  // body-frame change -> (x, y, theta)
  to_coordinates.topLeftCorner<2, 2>() << std::cos(g1.theta()), -std::sin(g1.theta()),
      std::sin(g1.theta()), std::cos(g1.theta());
  Eigen::VectorXd b(m), bd(m);
  for (std::size_t q = 0; q < times.size(); ++q) {
    const double t = times[q];
    gait.sample(t, b.data(), bd.data());
    const Eigen::Matrix3d w = weights[q] * to_coordinates * (g1_inv * poses[q]).adjoint();
    LocalQuantities at;
    const auto d = model.derivatives(b, directions(b), Need::Connection, &at);
    const Matrix3X& a = at.connection;
    for (int i = 0; i < m; ++i) {
      const Eigen::Vector3d u = d[i].connection * bd;
      const int rows = static_cast<int>(f.gait[i].size());
      for (int j = 0; j < rows; ++j) {
        const auto bj = basis.at(rows, j, t);
        out.displacement_gradient.col(vars.gait_offset(i) + j) +=
            w * (u * bj.value + a.col(i) * bj.rate);
      }
    }
    for (std::size_t k = 0; k < points.size(); ++k)
      out.displacement_gradient.col(points[k].index) += w * (d[m + k].connection * bd);
  }

  // Cost.
  if (f.fluid.re == Regime::Low) {
    double mean = 0.0;
    for (int q = 0; q < o.time_samples; ++q) {
      const double t = static_cast<double>(q) / o.time_samples;
      gait.sample(t, b.data(), bd.data());
      LocalQuantities at;
      const auto d = model.derivatives(b, directions(b), Need::Metric, &at);
      const Eigen::MatrixXd& mm = at.metric;
      const double power = std::max(0.0, bd.dot(mm * bd));  // as gait_cost
      mean += std::sqrt(power) / o.time_samples;
      if (!(power > 0.0)) continue;
      const double scale = 1.0 / (2.0 * std::sqrt(power) * o.time_samples);
      const Eigen::VectorXd mb = mm * bd;
      for (int i = 0; i < m; ++i) {
        const Eigen::MatrixXd& dm = d[i].metric;
        const double dp = bd.dot(dm * bd);
        const int rows = static_cast<int>(f.gait[i].size());
        for (int j = 0; j < rows; ++j) {
          const auto bj = basis.at(rows, j, t);
          out.cost_gradient(vars.gait_offset(i) + j) +=
              scale * (dp * bj.value + 2.0 * mb(i) * bj.rate);
        }
      }
      for (std::size_t k = 0; k < points.size(); ++k)
        out.cost_gradient(points[k].index) += scale * bd.dot(d[m + k].metric * bd);
    }
    out.cost = mean;
  } else {
    out.cost_exact = false;
    out.cost = gait_cost(model, gait, o.time_samples);
    for (int k = 0; k < n; ++k) {
      const double h = 1e-6 * std::max(1.0, std::abs(x(k)));
      Eigen::VectorXd xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      const GaitFile fp = vars.to_file(xp), fm = vars.to_file(xm);
      const double cp =
          gait_cost(SwimmerModel(fp.modes, fp.fluid, o.segments), fp.make_gait(), o.time_samples);
      const double cm =
          gait_cost(SwimmerModel(fm.modes, fm.fluid, o.segments), fm.make_gait(), o.time_samples);
      out.cost_gradient(k) = (cp - cm) / (2 * h);
    }
  }
  return out;
}

}  // namespace swimbench::optimizer
