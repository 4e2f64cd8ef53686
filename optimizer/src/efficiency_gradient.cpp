#include "swimbench/optimizer/efficiency_gradient.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <map>

#include "gait_basis.hpp"
#include "gauss_legendre.hpp"

namespace swimbench::optimizer {

namespace {

using detail::GaitBasis;
using detail::mode_points;

// High Re: cost = (mean_t r)^(1/4), r = F' M^-1 F with F = M bdd + C the generalised force and
// C = (sum_k dM/db_k bd_k) bd - 1/2 (bd' dM/db_l bd)_l. A gait control point moves b, bd and
// bdd by (beta, beta', beta'') along one shape variable i, so with a = M^-1 F,
//   dr = beta X_i + beta' Y_i + beta'' Z_i,
//   X_i = 2 a' dM_i bdd + 2 a' (D_bd dM_i) bd - bd' (D_a dM_i) bd - a' dM_i a,
//   Y_i = 2 a'(dM_i bd + Mdot e_i - ((dM_l bd)_i)_l),   Z_i = 2 F_i,
// where D_v dM_i is the derivative of dM/db_i along v: the second derivatives of M enter only
// along bd and along a, taken per sample by central differences of the exact dM/db (the model
// has no third-order kinematics), four evaluations whatever the number of modes. Mode control
// points: forward differences of the whole cost, whose sample grid is fixed so it is a smooth
// function of them.
void high_re_cost_gradient(const DesignVariables& vars, const Eigen::VectorXd& x,
                           const SwimmerModel& model, const Gait& gait, const GradientOptions& o,
                           GaitBasis& basis, PartsGradient& out) {
  const GaitFile f = vars.to_file(x);
  const int m = model.mode_count(), samples = o.time_samples;
  auto ws = model.make_workspace();
  LocalQuantities lq, plus, minus;
  Eigen::VectorXd b(m), bd(m), bdd(m), bp(m);
  std::vector<Eigen::MatrixXd> d_bd(m), d_a(m);
  // D_v dM_i for every i, by central differences along v.
  auto along = [&](const Eigen::VectorXd& v, std::vector<Eigen::MatrixXd>& out_d) {
    const double norm = v.norm();
    if (!(norm > 0.0)) {
      for (auto& d : out_d) d = Eigen::MatrixXd::Zero(m, m);
      return;
    }
    const double step = 1e-4 * std::max(1.0, b.norm()) / norm;
    bp = b + step * v;
    model.evaluate(bp.data(), Need::MetricDerivative, plus, ws);
    bp = b - step * v;
    model.evaluate(bp.data(), Need::MetricDerivative, minus, ws);
    for (int i = 0; i < m; ++i)
      out_d[i] = (plus.metric_derivative[i] - minus.metric_derivative[i]) / (2 * step);
  };
  Eigen::RowVectorXd grad = Eigen::RowVectorXd::Zero(vars.size());
  double mean_r = 0.0;
  for (int q = 0; q < samples; ++q) {
    const double t = static_cast<double>(q) / samples;
    gait.sample(t, b.data(), bd.data(), bdd.data());
    model.evaluate(b.data(), Need::MetricDerivative, lq, ws);
    const Eigen::MatrixXd& mm = lq.metric;
    const std::vector<Eigen::MatrixXd>& dm = lq.metric_derivative;
    Eigen::MatrixXd mdot = Eigen::MatrixXd::Zero(m, m);
    for (int k = 0; k < m; ++k) mdot += dm[k] * bd(k);
    Eigen::VectorXd force = mm * bdd + mdot * bd;
    for (int l = 0; l < m; ++l) force(l) -= 0.5 * bd.dot(dm[l] * bd);
    const Eigen::VectorXd a = mm.ldlt().solve(force);
    mean_r += a.dot(force) / samples;
    along(bd, d_bd);
    along(a, d_a);
    for (int i = 0; i < m; ++i) {
      Eigen::VectorXd dy = dm[i] * bd + mdot.col(i);
      for (int l = 0; l < m; ++l) dy(l) -= (dm[l] * bd)(i);
      const double xi =
          2 * a.dot(dm[i] * bdd) + 2 * a.dot(d_bd[i] * bd) - bd.dot(d_a[i] * bd) - a.dot(dm[i] * a);
      const double yi = 2 * a.dot(dy), zi = 2 * force(i);
      const int rows = static_cast<int>(f.gait[i].size());
      for (int j = 0; j < rows; ++j) {
        const auto bj = basis.at(rows, j, t);
        grad(vars.gait_offset(i) + j) +=
            (bj.value * xi + bj.rate * yi + bj.acceleration * zi) / samples;
      }
    }
  }
  out.cost = std::pow(std::max(0.0, mean_r), 0.25);
  const double outer = mean_r > 0 ? 0.25 * std::pow(mean_r, -0.75) : 0.0;
  out.cost_gradient = outer * grad;
  // Forward differences from the cost at x (computed above): one sweep per mode control point,
  // with an error of order step * (second derivative) / 2, about 1e-8 relative here.
  for (int i = 0; i < static_cast<int>(f.modes.size()); ++i)
    for (int j = 0; j < vars.mode_length(i); ++j) {
      const int k = vars.mode_offset(i) + j;
      const double step = 1e-7 * std::max(1.0, std::abs(x(k)));
      Eigen::VectorXd xp = x;
      xp(k) += step;
      const GaitFile fp = vars.to_file(xp);
      const double cp =
          gait_cost(SwimmerModel(fp.modes, fp.fluid, o.segments), fp.make_gait(), o.time_samples);
      out.cost_gradient(k) = (cp - out.cost) / step;
    }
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
  for (std::size_t q = 0; o.displacement_gradient && q < times.size(); ++q) {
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
    high_re_cost_gradient(vars, x, model, gait, o, basis, out);
  }
  return out;
}

}  // namespace swimbench::optimizer
