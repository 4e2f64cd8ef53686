#include "swimbench/optimizer/self_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gait_basis.hpp"

namespace swimbench::optimizer {

namespace {

// Body points evenly spaced in arclength, interpolated along the backbone polyline: point k
// lies between nodes seg[k] and seg[k] + 1 at fraction u[k] (fixed by the node grid alone).
struct BodyPoints {
  std::vector<std::size_t> seg;
  std::vector<double> u;
  std::vector<Eigen::Vector2d> p;
};

BodyPoints body_points(const BodyShape& shape, int count) {
  BodyPoints out;
  std::size_t seg = 0;
  for (int k = 0; k < count; ++k) {
    const double s = static_cast<double>(k) / (count - 1);
    while (seg + 2 < shape.s.size() && shape.s[seg + 1] < s) ++seg;
    const double u = (s - shape.s[seg]) / (shape.s[seg + 1] - shape.s[seg]);
    out.seg.push_back(seg);
    out.u.push_back(u);
    out.p.push_back((1.0 - u) * shape.point[seg] + u * shape.point[seg + 1]);
  }
  return out;
}

template <class F>
void for_far_pairs(const SelfCollisionOptions& o, F&& f) {
  for (int a = 0; a < o.body_points; ++a)
    for (int b = a + 1; b < o.body_points; ++b)
      if (static_cast<double>(b - a) / (o.body_points - 1) >= o.min_separation) f(a, b);
}

// Kreisselmeier-Steinhauser smooth maximum, shifted for stability; `weights` (if given) receives
// its derivative with respect to every gap, which sums to one.
double smooth_max(const std::vector<double>& gaps, double sharpness, std::vector<double>* weights) {
  const double top = *std::max_element(gaps.begin(), gaps.end());
  double sum = 0.0;
  for (const double g : gaps) sum += std::exp(sharpness * (g - top));
  if (weights) {
    weights->clear();
    for (const double g : gaps) weights->push_back(std::exp(sharpness * (g - top)) / sum);
  }
  return top + std::log(sum) / sharpness;
}

}  // namespace

SelfCollision self_collision(const SwimmerModel& model, const Gait& gait,
                             const SelfCollisionOptions& o) {
  std::vector<double> gaps;
  double min_d = std::numeric_limits<double>::infinity();
  for (int j = 0; j < o.time_samples; ++j) {
    const auto pts = body_points(model.shape(gait.shape(static_cast<double>(j) / o.time_samples)),
                                 o.body_points);
    for_far_pairs(o, [&](int a, int b) {
      const double d = (pts.p[a] - pts.p[b]).norm();
      min_d = std::min(min_d, d);
      gaps.push_back(o.clearance - d);
    });
  }
  return {min_d, smooth_max(gaps, o.sharpness, nullptr)};
}

namespace {

// Gap = clearance - |p_a - p_b|, weighted by the smooth maximum's weights w (from w[q] on, q
// advanced past this shape's pairs): back to the body points, then to the nodes they lie between.
void gap_adjoint_at_nodes(const SelfCollisionOptions& o, const BodyPoints& pts,
                          const std::vector<double>& w, std::size_t& q,
                          std::vector<Eigen::Vector2d>& node_bar) {
  std::fill(node_bar.begin(), node_bar.end(), Eigen::Vector2d::Zero());
  for_far_pairs(o, [&](int a, int b) {
    const Eigen::Vector2d diff = pts.p[a] - pts.p[b];
    const double d = diff.norm();
    const double wq = w[q++];
    if (wq < 1e-300 || d <= 0.0) return;
    const Eigen::Vector2d ga = -wq * diff / d;  // d gap / d p_a; d gap / d p_b = -ga
    node_bar[pts.seg[a]] += (1.0 - pts.u[a]) * ga;
    node_bar[pts.seg[a] + 1] += pts.u[a] * ga;
    node_bar[pts.seg[b]] -= (1.0 - pts.u[b]) * ga;
    node_bar[pts.seg[b] + 1] -= pts.u[b] * ga;
  });
}

// p_{n+1} = p_n + h_n / 2 ((cos, sin) theta_after(n) + (cos, sin) theta_before(n + 1)), p_0 = 0:
// theta_after(n) and theta_before(n + 1) move every node from n + 1 to the head.
void angle_adjoints(const BodyShape& shape, const std::vector<Eigen::Vector2d>& node_bar,
                    std::vector<double>& th_m_bar, std::vector<double>& th_p_bar) {
  std::fill(th_m_bar.begin(), th_m_bar.end(), 0.0);
  std::fill(th_p_bar.begin(), th_p_bar.end(), 0.0);
  Eigen::Vector2d suffix = Eigen::Vector2d::Zero();
  for (int n = static_cast<int>(node_bar.size()) - 2; n >= 0; --n) {
    suffix += node_bar[n + 1];
    const double half = 0.5 * (shape.s[n + 1] - shape.s[n]);
    const double ta = shape.theta_after[n], tb = shape.theta_before[n + 1];
    th_p_bar[n] += half * (-std::sin(ta) * suffix.x() + std::cos(ta) * suffix.y());
    th_m_bar[n + 1] += half * (-std::sin(tb) * suffix.x() + std::cos(tb) * suffix.y());
  }
}

}  // namespace

SelfCollisionGradient self_collision_gradient(const DesignVariables& vars, const Eigen::VectorXd& x,
                                              int segments, const SelfCollisionOptions& o) {
  const GaitFile f = vars.to_file(x);
  const SwimmerModel model(f.modes, f.fluid, segments);
  const Gait gait = f.make_gait();
  const int m = model.mode_count(), nodes = model.node_count();
  std::vector<BodyShape> shapes;
  std::vector<BodyPoints> points;
  std::vector<double> gaps;
  double min_d = std::numeric_limits<double>::infinity();
  for (int j = 0; j < o.time_samples; ++j) {
    shapes.push_back(model.shape(gait.shape(static_cast<double>(j) / o.time_samples)));
    points.push_back(body_points(shapes.back(), o.body_points));
    for_far_pairs(o, [&](int a, int b) {
      const double d = (points.back().p[a] - points.back().p[b]).norm();
      min_d = std::min(min_d, d);
      gaps.push_back(o.clearance - d);
    });
  }
  SelfCollisionGradient out;
  std::vector<double> w;
  out.value = {min_d, smooth_max(gaps, o.sharpness, &w)};
  out.gradient = Eigen::RowVectorXd::Zero(vars.size());

  std::vector<ShapeDirection> along_b;
  for (int i = 0; i < m; ++i) along_b.push_back(model.shape_direction(i));
  const auto mode_pts = detail::mode_points(vars);
  detail::GaitBasis basis;
  std::size_t q = 0;
  std::vector<Eigen::Vector2d> node_bar(nodes);
  std::vector<double> th_m_bar(nodes), th_p_bar(nodes);
  for (int j = 0; j < o.time_samples; ++j) {
    const double t = static_cast<double>(j) / o.time_samples;
    const BodyShape& shape = shapes[j];
    const BodyPoints& pts = points[j];
    gap_adjoint_at_nodes(o, pts, w, q, node_bar);
    angle_adjoints(shape, node_bar, th_m_bar, th_p_bar);
    auto along = [&](const ShapeDirection& dir) {
      double g = 0.0;
      for (int n = 0; n < nodes; ++n)
        g += th_m_bar[n] * dir.theta_before[n] + th_p_bar[n] * dir.theta_after[n];
      return g;
    };
    for (int i = 0; i < m; ++i) {
      const double gb = along(along_b[i]);
      const int rows = static_cast<int>(f.gait[i].size());
      for (int k = 0; k < rows; ++k)
        out.gradient(vars.gait_offset(i) + k) += gb * basis.at(rows, k, t).value;
    }
    if (!mode_pts.empty()) {
      const Eigen::VectorXd b = gait.shape(t);
      for (const auto& mp : mode_pts)
        out.gradient(mp.index) += along(model.mode_direction(
            b, mp.mode, [&](double s, bool after) { return mp.basis.tangent_angle(s, after); }));
    }
  }
  return out;
}

}  // namespace swimbench::optimizer
