#include "swimbench/optimizer/efficiency_gradient.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "gait_basis.hpp"
#include "gauss_legendre.hpp"

namespace swimbench::optimizer {

namespace {

using detail::GaitBasis;
using detail::mode_points;
using detail::ModePoint;

// Every free mode control point's tangent-angle profile at the nodes (tail and head side).
struct ModeProfiles {
  ModeProfiles(const SwimmerModel& model, const std::vector<ModePoint>& free_points)
      : points(free_points) {
    for (const auto& p : points) {
      std::vector<double> pb, pa;
      for (double s : model.nodes()) {
        pb.push_back(p.basis.tangent_angle(s, false));
        pa.push_back(p.basis.tangent_angle(s, true));
      }
      before.push_back(std::move(pb));
      after.push_back(std::move(pa));
      free.push_back(p.mode);
    }
    std::sort(free.begin(), free.end());
    free.erase(std::unique(free.begin(), free.end()), free.end());
  }
  const std::vector<ModePoint>& points;
  std::vector<std::vector<double>> before, after;
  std::vector<int> free;  // the modes that have free points
};

// What a scalar's sensitivities weigh on each mode, summed over all samples: a mode point's
// derivative is then one dot product with its profile at the end, however many samples and
// points there are.
class ModePointSums {
 public:
  ModePointSums(const ModeProfiles& profiles, int modes)
      : profiles_(profiles), before_(modes), after_(modes) {}
  void add(const ShapeSensitivity& s, const double* b, double scale) {
    for (int i : profiles_.free) s.mode_weights(i, b[i], scale, before_[i], after_[i]);
  }
  // The sensitivity against the change of each mode direction's angles as b moves by v.
  void add_angles(const ShapeSensitivity& s, const double* v, double scale) {
    for (int i : profiles_.free) s.angle_weights(scale * v[i], before_[i], after_[i]);
  }
  double value(std::size_t k) const {
    const int i = profiles_.points[k].mode;
    double sum = 0.0;
    for (std::size_t n = 0; n < before_[i].size(); ++n)
      sum += before_[i][n] * profiles_.before[k][n] + after_[i][n] * profiles_.after[k][n];
    return sum;
  }

 private:
  const ModeProfiles& profiles_;
  std::vector<std::vector<double>> before_, after_;
};

std::vector<ShapeDirection> shape_directions(const SwimmerModel& model) {
  std::vector<ShapeDirection> out;
  for (int i = 0; i < model.mode_count(); ++i) out.push_back(model.shape_direction(i));
  return out;
}

// What the gradient's three parts (displacement, low-Re cost, high-Re cost) share, made once.
struct GradientParts {
  const DesignVariables& vars;
  const SwimmerModel& model;
  const Gait& gait;
  const GradientOptions& o;
  const ModeProfiles& profiles;
  GaitBasis basis;
  std::vector<ShapeDirection> dirs;
  SwimmerModel::Workspace ws;
};

// High Re: cost = (mean_t r)^(1/4), r = F' M^-1 F with F = M bdd + C the generalised force and
// C = (sum_k dM/db_k bd_k) bd - 1/2 (bd' dM/db_l bd)_l. With a = M^-1 F, a change delta of M's
// dependence on the shape (a shape variable b_i, or a mode's profile) changes r by
//   <delta M, 2 a bdd' - a a'> + D_bd <delta M, 2 a bd'> - D_a <delta M, bd bd'>
// (D_v the derivative along v of the shape), and a gait control point also moves bd and bdd:
//   Y_i = 2 a'(dM_i bd + Mdot e_i - ((dM_l bd)_i)_l) per unit bd_i,   Z_i = 2 F_i per unit bdd_i.
// The three bracketed scalars are metric sensitivities; the last two with their exact rate of
// change along bd and along a (the reverse pass on dual numbers). A mode direction's angles are
// b_i phi, so its value's rate along v also has v_i phi against the sensitivity itself.
void high_re_cost_gradient(GradientParts& p, PartsGradient& out) {
  auto& [vars, model, gait, o, profiles, basis, dirs, ws] = p;
  const int m = model.mode_count(), samples = o.time_samples;
  const auto& points = profiles.points;
  ModePointSums mode_sums(profiles, m);
  LocalQuantities lq;
  Eigen::VectorXd b(m), bd(m), bdd(m);
  ShapeSensitivity value, rate;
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
    // <delta M, 2 a bdd' - a a'> = a' (delta M) (2 bdd - a).
    const ShapeSensitivity s0 = model.metric_sensitivity(b.data(), a, 2 * bdd - a, ws);
    Eigen::VectorXd xi(m);
    for (int i = 0; i < m; ++i) xi(i) = s0.dot(dirs[i]);
    mode_sums.add(s0, b.data(), 1.0 / samples);
    auto along = [&](const Eigen::VectorXd& v, const Eigen::VectorXd& l, const Eigen::VectorXd& r,
                     double sign) {
      model.metric_sensitivity_rate(b.data(), v, l, r, value, rate);
      for (int i = 0; i < m; ++i) xi(i) += sign * rate.dot(dirs[i]);
      mode_sums.add(rate, b.data(), sign / samples);
      mode_sums.add_angles(value, v.data(), sign / samples);
    };
    along(bd, 2 * a, bd, 1.0);
    along(a, bd, bd, -1.0);
    for (int i = 0; i < m; ++i) {
      Eigen::VectorXd dy = dm[i] * bd + mdot.col(i);
      for (int l = 0; l < m; ++l) dy(l) -= (dm[l] * bd)(i);
      const double yi = 2 * a.dot(dy), zi = 2 * force(i);
      const int rows = static_cast<int>(vars.start().gait[i].size());
      for (int j = 0; j < rows; ++j) {
        const auto bj = basis.at(rows, j, t);
        grad(vars.gait_offset(i) + j) +=
            (bj.value * xi(i) + bj.rate * yi + bj.acceleration * zi) / samples;
      }
    }
  }
  out.cost = std::pow(std::max(0.0, mean_r), 0.25);
  const double outer = mean_r > 0 ? 0.25 * std::pow(mean_r, -0.75) : 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) grad(points[k].index) = mode_sums.value(k);
  out.cost_gradient = outer * grad;
}

// d(cost)/dx at low Re: the cost is the mean of sqrt(bd' M bd) over the time samples.
void low_re_cost_gradient(GradientParts& p, PartsGradient& out) {
  auto& [vars, model, gait, o, profiles, basis, dirs, ws] = p;
  const int m = model.mode_count();
  const auto& points = profiles.points;
  Eigen::VectorXd b(m), bd(m);
  ModePointSums cost_sums(profiles, m);
  double mean = 0.0;
  for (int q = 0; q < o.time_samples; ++q) {
    const double t = static_cast<double>(q) / o.time_samples;
    gait.sample(t, b.data(), bd.data());
    LocalQuantities at;
    // Sensitivity of bd' dM bd.
    const ShapeSensitivity sens = model.metric_sensitivity(b.data(), bd, bd, ws, &at);
    const Eigen::MatrixXd& mm = at.metric;
    const double power = std::max(0.0, bd.dot(mm * bd));  // as gait_cost
    mean += std::sqrt(power) / o.time_samples;
    if (!(power > 0.0)) continue;
    const double scale = 1.0 / (2.0 * std::sqrt(power) * o.time_samples);
    const Eigen::VectorXd mb = mm * bd;
    for (int i = 0; i < m; ++i) {
      const double dp = sens.dot(dirs[i]);
      const int rows = static_cast<int>(vars.start().gait[static_cast<std::size_t>(i)].size());
      for (int j = 0; j < rows; ++j) {
        const auto bj = basis.at(rows, j, t);
        out.cost_gradient(vars.gait_offset(i) + j) +=
            scale * (dp * bj.value + 2.0 * mb(i) * bj.rate);
      }
    }
    cost_sums.add(sens, b.data(), scale);
  }
  for (std::size_t k = 0; k < points.size(); ++k)
    out.cost_gradient(points[k].index) += cost_sums.value(k);
  out.cost = mean;
}

// The Gauss points of every knot interval of the gait (times and weights over one cycle).
void gauss_times(const Gait& gait, int gauss_points, std::vector<double>& times,
                 std::vector<double>& weights) {
  std::vector<double> gx, gw;
  detail::gauss_legendre(gauss_points, gx, gw);
  const auto knots = gait.breakpoints();
  for (std::size_t k = 0; k + 1 < knots.size(); ++k)
    for (int q = 0; q < gauss_points; ++q) {
      times.push_back(knots[k] + gx[q] * (knots[k + 1] - knots[k]));
      weights.push_back(gw[q] * (knots[k + 1] - knots[k]));
    }
}

// The displacement over one cycle and (o.displacement_gradient) its gradient: the end pose's
// change is the sum over the Gauss points of lambda_r . (dA bd), lambda_r carried to the end.
void displacement_gradient(GradientParts& p, PartsGradient& out) {
  auto& [vars, model, gait, o, profiles, basis, dirs, ws] = p;
  const int m = model.mode_count();
  const auto& points = profiles.points;
  std::vector<double> times, weights;
  gauss_times(gait, o.gauss_points, times, weights);
  std::vector<SE2> poses;
  const auto integration = exact_displacement(model, gait, o.tolerance, times, poses);
  out.displacement = integration.displacement;
  out.step_times = integration.step_times;
  if (!o.displacement_gradient) return;
  const SE2 g1 = out.displacement, g1_inv = g1.inverse();
  Eigen::Matrix3d to_coordinates =
      Eigen::Matrix3d::Identity();  // body-frame change -> (x, y, theta)
  to_coordinates.topLeftCorner<2, 2>() << std::cos(g1.theta()), -std::sin(g1.theta()),
      std::sin(g1.theta()), std::cos(g1.theta());
  Eigen::VectorXd b(m), bd(m);
  std::vector<ModePointSums> displacement_sums(3, ModePointSums(profiles, m));
  std::vector<Eigen::Vector3d> lambda(3);
  for (std::size_t q = 0; q < times.size(); ++q) {
    const double t = times[q];
    gait.sample(t, b.data(), bd.data());
    // Row r of the end pose's change is lambda_r . (dA bd) with lambda_r row r of w.
    const Eigen::Matrix3d w = weights[q] * to_coordinates * (g1_inv * poses[q]).adjoint();
    for (int r = 0; r < 3; ++r) lambda[r] = w.row(r).transpose();
    LocalQuantities at;
    const auto sens = model.connection_sensitivities(b.data(), bd.data(), lambda, ws, &at);
    for (int r = 0; r < 3; ++r) {
      for (int i = 0; i < m; ++i) {
        const double u = sens[r].dot(dirs[i]), rate = lambda[r].dot(at.connection.col(i));
        const int rows = static_cast<int>(vars.start().gait[static_cast<std::size_t>(i)].size());
        for (int j = 0; j < rows; ++j) {
          const auto bj = basis.at(rows, j, t);
          out.displacement_gradient(r, vars.gait_offset(i) + j) += u * bj.value + rate * bj.rate;
        }
      }
      displacement_sums[r].add(sens[r], b.data(), 1.0);
    }
  }
  for (int r = 0; r < 3; ++r)
    for (std::size_t k = 0; k < points.size(); ++k)
      out.displacement_gradient(r, points[k].index) += displacement_sums[r].value(k);
}

}  // namespace

PartsGradient parts_gradient(const DesignVariables& vars, const Eigen::VectorXd& x,
                             const GradientOptions& o) {
  const GaitFile f = vars.to_file(x);
  const SwimmerModel model(f.modes, f.fluid, o.segments);
  const Gait gait = f.make_gait();
  const int n = vars.size();
  PartsGradient out;
  out.displacement_gradient = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
  out.cost_gradient = Eigen::RowVectorXd::Zero(n);
  const std::vector<ModePoint> points = mode_points(vars);  // the profiles refer to them
  const ModeProfiles profiles(model, points);
  GradientParts parts{
      vars, model, gait, o, profiles, {}, shape_directions(model), model.make_workspace()};
  displacement_gradient(parts, out);
  if (f.fluid.re == Regime::Low)
    low_re_cost_gradient(parts, out);
  else
    high_re_cost_gradient(parts, out);
  return out;
}

}  // namespace swimbench::optimizer
