#include "swimbench/optimizer/swimmer_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "row_block.hpp"

namespace swimbench::optimizer {

namespace {
constexpr double kSnap = 1e-12;
constexpr int kMaxFusedModes = 10;  // the flexible swimmer of the paper has 10

// Adds w * sum_r mu_r g_r^T g_r to the upper triangle of the column-major d x d array `full`
// (g is 3 x d, row-major), rows 0..rows-1 of the result only (the connection needs the top
// three). One fused pass: this is the model's innermost loop, so small sizes are compiled
// with D and the row count known.
template <int D, bool kRotational>
void add_outer_fixed(const double* __restrict g, int d, const double* c, int rows,
                     double* __restrict full) {
  const int n = D > 0 ? D : d;
  const double* __restrict r0 = g;
  const double* __restrict r1 = g + n;
  const double* __restrict r2 = g + 2 * n;
  for (int b = 0; b < n; ++b) {
    const double x0 = c[0] * r0[b], x1 = c[1] * r1[b], x2 = kRotational ? c[2] * r2[b] : 0.0;
    double* __restrict col = full + b * n;
    const int top = b < rows ? b : rows - 1;
    for (int a = 0; a <= top; ++a)
      col[a] += x0 * r0[a] + x1 * r1[a] + (kRotational ? x2 * r2[a] : 0.0);
  }
}

template <bool kRotational>
void add_outer_dispatch(const double* g, int d, const double* c, int rows, double* full) {
  switch (d) {
    case 4:
      return add_outer_fixed<4, kRotational>(g, d, c, rows, full);
    case 5:
      return add_outer_fixed<5, kRotational>(g, d, c, rows, full);
    case 6:
      return add_outer_fixed<6, kRotational>(g, d, c, rows, full);
    case 7:
      return add_outer_fixed<7, kRotational>(g, d, c, rows, full);
    default:
      return add_outer_fixed<0, kRotational>(g, d, c, rows, full);
  }
}

void add_outer(const double* g, int d, const Eigen::Vector3d& mu, double w, int rows,
               double* full) {
  const double c[3] = {w * mu[0], w * mu[1], w * mu[2]};
  // Low Re has no rotational drag: skip the third row's products altogether.
  if (mu[2] == 0.0)
    add_outer_dispatch<false>(g, d, c, rows, full);
  else
    add_outer_dispatch<true>(g, d, c, rows, full);
}

// d/db of the above: w * sum_r mu_r (dg_r^T g_r + g_r^T dg_r), upper triangle.
void add_outer_derivative(const double* __restrict g, const double* __restrict dg, int d,
                          const Eigen::Vector3d& mu, double w, double* __restrict full) {
  for (int r = 0; r < 3; ++r) {
    const double c = w * mu[r];
    if (c == 0.0) continue;
    const double* __restrict row = g + r * d;
    const double* __restrict drow = dg + r * d;
    for (int b = 0; b < d; ++b) {
      double* __restrict col = full + b * d;
      for (int a = 0; a <= b; ++a) col[a] += c * (drow[a] * row[b] + row[a] * drow[b]);
    }
  }
}

// Calls run.operator()<M>() with M == m known at compile time (1 <= m <= kMaxFusedModes).
template <int M = 1, class Run>
void dispatch_modes(int m, Run& run) {
  if constexpr (M < kMaxFusedModes) {
    if (m != M) return dispatch_modes<M + 1>(m, run);
  }
  run.template operator()<M>();
}

// Mirrors the upper triangle into the lower one.
void symmetrise(Eigen::MatrixXd& m) {
  for (int b = 0; b < m.cols(); ++b)
    for (int a = 0; a < b; ++a) m(b, a) = m(a, b);
}
}  // namespace

SwimmerModel::SwimmerModel(Design design, FluidModel fluid, int segments)
    : design_(std::move(design)), fluid_(fluid), mu_(fluid.local_metric()), segments_(segments) {
  if (segments < 2) throw std::invalid_argument("a swimmer needs at least 2 segments");
  if (design_.empty()) throw std::invalid_argument("a swimmer needs at least one shape mode");
  m_ = static_cast<int>(design_.size());
  for (int j = 0; j <= segments; ++j) s_.push_back(static_cast<double>(j) / segments);
  for (const auto& mode : design_) {
    const auto js = mode.joint_position();
    if (!js) continue;
    auto it = std::lower_bound(s_.begin(), s_.end(), *js - kSnap);
    if (it != s_.end() && std::abs(*it - *js) <= kSnap)
      *it = *js;  // a grid node already there: put it exactly on the joint
    else
      s_.insert(it, *js);
  }
  const int nodes = node_count();
  for (int n = 0; n + 1 < nodes; ++n) h_.push_back(s_[n + 1] - s_[n]);
  Th_m.resize(nodes * m_);
  Th_p.resize(nodes * m_);
  jump_.assign(nodes, false);
  for (int n = 0; n < nodes; ++n)
    for (int i = 0; i < m_; ++i) {
      Th_m[n * m_ + i] = design_[i].tangent_angle(s_[n], false);
      Th_p[n * m_ + i] = design_[i].tangent_angle(s_[n], true);
      if (Th_m[n * m_ + i] != Th_p[n * m_ + i]) jump_[n] = true;
    }
  mean_theta_rate_ = Eigen::RowVectorXd::Zero(m_);
  for (int n = 0; n + 1 < nodes; ++n)
    for (int i = 0; i < m_; ++i)
      mean_theta_rate_(i) += h_[n] / 2.0 * (Th_p[n * m_ + i] + Th_m[(n + 1) * m_ + i]);
}

SwimmerModel::Workspace SwimmerModel::make_workspace() const {
  Workspace ws;
  const int nodes = node_count(), d = 3 + m_;
  for (auto* v : {&ws.th_m, &ws.th_p, &ws.cos_m, &ws.sin_m, &ws.cos_p, &ws.sin_p}) v->resize(nodes);
  ws.px.resize(nodes);
  ws.py.resize(nodes);
  ws.dpx.resize(nodes * m_);
  ws.dpy.resize(nodes * m_);
  for (auto* v : {&ws.g_prev, &ws.g_cur, &ws.g_mid}) v->resize(3 * d);
  ws.full.resize(d, d);
  return ws;
}

void SwimmerModel::kinematics(const double* b, bool second_order, Workspace& ws) const {
  const int nodes = node_count();
  for (int n = 0; n < nodes; ++n) {
    double tm = 0.0, tp = 0.0;
    for (int i = 0; i < m_; ++i) {
      tm += Th_m[n * m_ + i] * b[i];
      tp += Th_p[n * m_ + i] * b[i];
    }
    ws.th_m[n] = tm;
    ws.th_p[n] = tp;
    ws.cos_m[n] = std::cos(tm);
    ws.sin_m[n] = std::sin(tm);
    if (jump_[n]) {
      ws.cos_p[n] = std::cos(tp);
      ws.sin_p[n] = std::sin(tp);
    } else {
      ws.cos_p[n] = ws.cos_m[n];
      ws.sin_p[n] = ws.sin_m[n];
    }
  }
  if (second_order) {
    ws.ddpx.assign(nodes * m_ * m_, 0.0);
    ws.ddpy.assign(nodes * m_ * m_, 0.0);
  }
  ws.px[0] = ws.py[0] = 0.0;
  for (int i = 0; i < m_; ++i) ws.dpx[i] = ws.dpy[i] = 0.0;
  for (int n = 0; n + 1 < nodes; ++n) {
    const double half = h_[n] / 2.0;
    const double ca = ws.cos_p[n], sa = ws.sin_p[n];
    const double cb = ws.cos_m[n + 1], sb = ws.sin_m[n + 1];
    ws.px[n + 1] = ws.px[n] + half * (ca + cb);
    ws.py[n + 1] = ws.py[n] + half * (sa + sb);
    const double* ta = &Th_p[n * m_];
    const double* tb = &Th_m[(n + 1) * m_];
    for (int i = 0; i < m_; ++i) {
      // d/db of (cos, sin)(theta) is (-sin, cos)(theta) dtheta/db.
      ws.dpx[(n + 1) * m_ + i] = ws.dpx[n * m_ + i] + half * (-sa * ta[i] - sb * tb[i]);
      ws.dpy[(n + 1) * m_ + i] = ws.dpy[n * m_ + i] + half * (ca * ta[i] + cb * tb[i]);
    }
    if (second_order) {
      const int m2 = m_ * m_;
      for (int i = 0; i < m_; ++i)
        for (int k = 0; k < m_; ++k) {
          const int o = i * m_ + k;
          const double wa = ta[i] * ta[k], wb = tb[i] * tb[k];
          ws.ddpx[(n + 1) * m2 + o] = ws.ddpx[n * m2 + o] - half * (ca * wa + cb * wb);
          ws.ddpy[(n + 1) * m2 + o] = ws.ddpy[n * m2 + o] - half * (sa * wa + sb * wb);
        }
    }
  }
}

// The 3 x (3+m) map from [xi_tail; bdot] to the local body velocity [v_t, v_n, omega] of the
// frame at a node: [Ad_{g^-1}, shape part]. `after` picks the head side of a joint.
void SwimmerModel::node_row_block(int n, bool after, const Workspace& ws, double* g) const {
  const double* tr = after ? &Th_p[n * m_] : &Th_m[n * m_];
  const double c = after ? ws.cos_p[n] : ws.cos_m[n], s = after ? ws.sin_p[n] : ws.sin_m[n];
  detail::row_block(m_, tr, c, s, ws.px[n], ws.py[n], &ws.dpx[n * m_], &ws.dpy[n * m_], g);
}

void SwimmerModel::tangent_row_block(int n, bool after, const NodeTangent& t, const Workspace& ws,
                                     const double* g, double* dg) const {
  const int d = 3 + m_;
  const double dth = after ? t.th_p[n] : t.th_m[n];
  const double c = after ? ws.cos_p[n] : ws.cos_m[n], s = after ? ws.sin_p[n] : ws.sin_m[n];
  // Rotating the frame: d(R^T w)/dtheta = (l_y, -l_x) for l = R^T w.
  for (int col = 0; col < d; ++col) {
    dg[col] = g[d + col] * dth;
    dg[d + col] = -g[col] * dth;
    dg[2 * d + col] = 0.0;
  }
  // Moving the point: column 2 holds R^T perp(p), perp(p) = (-p_y, p_x).
  const double qx = -t.py[n], qy = t.px[n];
  dg[2] += c * qx + s * qy;
  dg[d + 2] += -s * qx + c * qy;
  for (int i = 0; i < m_; ++i) {
    const double vx = t.Px[n * m_ + i], vy = t.Py[n * m_ + i];
    dg[3 + i] += c * vx + s * vy;
    dg[d + 3 + i] += -s * vx + c * vy;
    if (!t.Th_m.empty()) dg[2 * d + 3 + i] = after ? t.Th_p[n * m_ + i] : t.Th_m[n * m_ + i];
  }
}

std::vector<SwimmerModel::NodeTangent> SwimmerModel::shape_tangents(const Workspace& ws) const {
  // Along b_k: theta moves by Theta_k, positions by dp/db_k, their shape derivatives by d2p.
  const int nodes = node_count(), m2 = m_ * m_;
  std::vector<NodeTangent> out(m_);
  for (int k = 0; k < m_; ++k) {
    auto& t = out[k];
    t.th_m.resize(nodes), t.th_p.resize(nodes), t.px.resize(nodes), t.py.resize(nodes);
    t.Px.resize(nodes * m_), t.Py.resize(nodes * m_);
    for (int n = 0; n < nodes; ++n) {
      t.th_m[n] = Th_m[n * m_ + k];
      t.th_p[n] = Th_p[n * m_ + k];
      t.px[n] = ws.dpx[n * m_ + k];
      t.py[n] = ws.dpy[n * m_ + k];
      for (int i = 0; i < m_; ++i) {
        t.Px[n * m_ + i] = ws.ddpx[n * m2 + i * m_ + k];
        t.Py[n * m_ + i] = ws.ddpy[n * m2 + i * m_ + k];
      }
    }
  }
  return out;
}

SwimmerModel::NodeTangent SwimmerModel::tangent_of(const ShapeDirection& dir,
                                                   const Workspace& ws) const {
  const int nodes = node_count();
  if (static_cast<int>(dir.theta_before.size()) != nodes ||
      static_cast<int>(dir.theta_after.size()) != nodes)
    throw std::invalid_argument("a shape direction needs one angle change per node");
  const bool profiles = !dir.profile_before.empty();
  NodeTangent t;
  t.th_m = dir.theta_before;
  t.th_p = dir.theta_after;
  if (profiles) t.Th_m = dir.profile_before, t.Th_p = dir.profile_after;
  t.px.assign(nodes, 0.0), t.py.assign(nodes, 0.0), t.Px.assign(nodes * m_, 0.0),
      t.Py.assign(nodes * m_, 0.0);
  // The trapezoidal backbone of kinematics(), differentiated along the direction.
  for (int n = 0; n + 1 < nodes; ++n) {
    const double half = h_[n] / 2.0;
    const double ca = ws.cos_p[n], sa = ws.sin_p[n], cb = ws.cos_m[n + 1], sb = ws.sin_m[n + 1];
    const double da = t.th_p[n], db = t.th_m[n + 1];
    t.px[n + 1] = t.px[n] + half * (-sa * da - sb * db);
    t.py[n + 1] = t.py[n] + half * (ca * da + cb * db);
    for (int i = 0; i < m_; ++i) {
      const double ta = Th_p[n * m_ + i], tb = Th_m[(n + 1) * m_ + i];
      const double pa = profiles ? t.Th_p[n * m_ + i] : 0.0,
                   pb = profiles ? t.Th_m[(n + 1) * m_ + i] : 0.0;
      t.Px[(n + 1) * m_ + i] =
          t.Px[n * m_ + i] + half * (-ca * da * ta - sa * pa - cb * db * tb - sb * pb);
      t.Py[(n + 1) * m_ + i] =
          t.Py[n * m_ + i] + half * (-sa * da * ta + ca * pa - sb * db * tb + cb * pb);
    }
  }
  return t;
}

SwimmerModel::CentreSums SwimmerModel::centre_of(const NodeTangent& t) const {
  CentreSums c;
  c.rate.setZero(2, m_);
  c.theta_rate.setZero(m_);
  for (int n = 0; n + 1 < node_count(); ++n) {
    const double half = h_[n] / 2.0;
    c.cx += half * (t.px[n] + t.px[n + 1]);
    c.cy += half * (t.py[n] + t.py[n + 1]);
    c.mean_theta += half * (t.th_p[n] + t.th_m[n + 1]);
    for (int i = 0; i < m_; ++i) {
      c.rate(0, i) += half * (t.Px[n * m_ + i] + t.Px[(n + 1) * m_ + i]);
      c.rate(1, i) += half * (t.Py[n * m_ + i] + t.Py[(n + 1) * m_ + i]);
      if (!t.Th_m.empty())
        c.theta_rate(i) += half * (t.Th_p[n * m_ + i] + t.Th_m[(n + 1) * m_ + i]);
    }
  }
  return c;
}

void SwimmerModel::generic_quadrature(const std::vector<NodeTangent>& tangents, int rows,
                                      Workspace& ws, CentreSums& centre) const {
  const bool deriv = !tangents.empty();
  const int nt = static_cast<int>(tangents.size());
  const int nodes = node_count(), d = 3 + m_, blk = 3 * d;
  for (auto* v : {&ws.dg_prev, &ws.dg_cur, &ws.dg_mid})
    v->resize(static_cast<std::size_t>(blk) * std::max(1, nt));
  ws.full.setZero();
  ws.dfull.resize(nt);
  for (auto& f : ws.dfull) f.setZero(d, d);
  auto add = [&](const double* g, const double* dg, double w) {
    add_outer(g, d, mu_, w, rows, ws.full.data());
    for (int k = 0; k < nt; ++k)
      add_outer_derivative(g, dg + k * blk, d, mu_, w, ws.dfull[k].data());
  };
  auto block = [&](int n, bool after, std::vector<double>& g, std::vector<double>& dg) {
    node_row_block(n, after, ws, g.data());
    for (int k = 0; k < nt; ++k)
      tangent_row_block(n, after, tangents[k], ws, g.data(), dg.data() + k * blk);
  };
  // Piecewise-linear local velocity, integrated exactly: Simpson's weights on the ends and the
  // mean of the ends; a continuous node's two end weights merge.
  for (int n = 0; n < nodes; ++n) {
    const double left = n > 0 ? h_[n - 1] : 0.0, right = n + 1 < nodes ? h_[n] : 0.0;
    block(n, false, ws.g_cur, ws.dg_cur);
    if (n > 0) {
      for (int q = 0; q < blk; ++q) ws.g_mid[q] = 0.5 * (ws.g_prev[q] + ws.g_cur[q]);
      if (deriv)
        for (int q = 0; q < blk * nt; ++q) ws.dg_mid[q] = 0.5 * (ws.dg_prev[q] + ws.dg_cur[q]);
      add(ws.g_mid.data(), ws.dg_mid.data(), 4.0 * left / 6.0);
    }
    if (!jump_[n]) {
      add(ws.g_cur.data(), ws.dg_cur.data(), (left + right) / 6.0);
      std::swap(ws.g_prev, ws.g_cur);
      std::swap(ws.dg_prev, ws.dg_cur);
    } else {
      add(ws.g_cur.data(), ws.dg_cur.data(), left / 6.0);
      block(n, true, ws.g_prev, ws.dg_prev);
      add(ws.g_prev.data(), ws.dg_prev.data(), right / 6.0);
    }
  }
  // Reported frame: centroid and mean tangent angle (trapezoid, exact on straight links).
  double cx = 0.0, cy = 0.0, mt = 0.0;
  auto& dc = centre.rate;
  dc.setZero(2, m_);
  for (int n = 0; n + 1 < nodes; ++n) {
    const double half = h_[n] / 2.0;
    cx += half * (ws.px[n] + ws.px[n + 1]);
    cy += half * (ws.py[n] + ws.py[n + 1]);
    mt += half * (ws.th_p[n] + ws.th_m[n + 1]);
    for (int i = 0; i < m_; ++i) {
      dc(0, i) += half * (ws.dpx[n * m_ + i] + ws.dpx[(n + 1) * m_ + i]);
      dc(1, i) += half * (ws.dpy[n * m_ + i] + ws.dpy[(n + 1) * m_ + i]);
    }
  }
  centre.cx = cx;
  centre.cy = cy;
  centre.mean_theta = mt;
}

void SwimmerModel::finish(Need need, const CentreSums& centre, LocalQuantities& out,
                          Workspace& ws) const {
  const bool deriv = need == Need::MetricDerivative;
  symmetrise(ws.full);

  const Eigen::Matrix3d mff = ws.full.topLeftCorner<3, 3>();
  const Eigen::Matrix3d mff_inv = mff.inverse();
  const Matrix3X x = mff_inv * ws.full.topRightCorner(3, m_);  // = -tail connection
  out.tail_connection = -x;

  const double mt = centre.mean_theta;
  const auto& dc = centre.rate;
  out.reported_frame = SE2(centre.cx, centre.cy, mt);
  const Eigen::Matrix3d ad_inv = out.reported_frame.inverse().adjoint();
  const double c = std::cos(mt), s = std::sin(mt);
  Eigen::Matrix2d rt;
  rt << c, s, -s, c;
  out.connection = ad_inv * out.tail_connection;
  out.connection.topRows<2>() += rt * dc;
  out.connection.row(2) += mean_theta_rate_;

  if (need == Need::Connection) return;
  out.pulled_back_metric = ws.full;
  const auto mfb = ws.full.topRightCorner(3, m_);
  out.metric = ws.full.bottomRightCorner(m_, m_) - mfb.transpose() * x;
  if (!deriv) return;
  out.metric_derivative.resize(m_);
  for (int k = 0; k < m_; ++k) {
    symmetrise(ws.dfull[k]);
    const Eigen::Matrix3d dff = ws.dfull[k].topLeftCorner<3, 3>();
    const Eigen::MatrixXd dfb = ws.dfull[k].topRightCorner(3, m_);
    const Eigen::MatrixXd t = dfb.transpose() * x;
    // Derivative of the Schur complement Mbb - Mfb^T Mff^-1 Mfb.
    out.metric_derivative[k] =
        ws.dfull[k].bottomRightCorner(m_, m_) - t - t.transpose() + x.transpose() * dff * x;
  }
}

void SwimmerModel::evaluate_generic(const double* b, Need need, LocalQuantities& out,
                                    Workspace& ws) const {
  CentreSums centre;
  const bool deriv = need == Need::MetricDerivative;
  kinematics(b, deriv, ws);
  generic_quadrature(deriv ? shape_tangents(ws) : std::vector<NodeTangent>{},
                     need == Need::Connection ? 3 : 3 + m_, ws, centre);
  finish(need, centre, out, ws);
}

void SwimmerModel::evaluate(const double* b, Need need, LocalQuantities& out, Workspace& ws) const {
  if (need == Need::MetricDerivative || m_ > kMaxFusedModes)
    return evaluate_generic(b, need, out, ws);
  CentreSums centre;
  const bool rot = mu_[2] != 0.0, all = need != Need::Connection;
  auto run = [&]<int M>() {
    if (rot && all)
      fused_quadrature<M, true, true>(b, ws, centre);
    else if (rot)
      fused_quadrature<M, true, false>(b, ws, centre);
    else if (all)
      fused_quadrature<M, false, true>(b, ws, centre);
    else
      fused_quadrature<M, false, false>(b, ws, centre);
  };
  dispatch_modes(m_, run);
  finish(need, centre, out, ws);
}

namespace {

// Rank-3 update of the upper triangle of f (D x D, column-major; only the first kRows rows) with
// w * G^T mu G for G = [r0; r1; r2], the rows of g.
template <int D, int kRows, bool kRotational>
inline void accumulate_outer(double* f, const double* g, double w, const double* mu) {
  const double* r0 = g;
  const double* r1 = g + D;
  const double* r2 = g + 2 * D;
  for (int c = 0; c < D; ++c) {
    const double x0 = w * mu[0] * r0[c], x1 = w * mu[1] * r1[c],
                 x2 = kRotational ? w * mu[2] * r2[c] : 0.0;
    const int top = c < kRows ? c : kRows - 1;
    for (int a = 0; a <= top; ++a)
      f[c * D + a] += x0 * r0[a] + x1 * r1[a] + (kRotational ? x2 * r2[a] : 0.0);
  }
}

// The three rows (x, y, theta in the body frame) of a node's velocity map G at tangent angle
// (c, s) = (cos, sin) theta, position (px, py), shape derivative P of the position and tr of
// the angle.
template <int M>
inline void build_node_rows(double c, double s, double px, double py, const double* P,
                            const double* tr, double* g) {
  constexpr int D = 3 + M;
  g[0] = c, g[D] = -s, g[2 * D] = 0.0;
  g[1] = s, g[D + 1] = c, g[2 * D + 1] = 0.0;
  g[2] = s * px - c * py, g[D + 2] = c * px + s * py, g[2 * D + 2] = 1.0;
  for (int i = 0; i < M; ++i) {
    g[3 + i] = c * P[2 * i] + s * P[2 * i + 1];
    g[D + 3 + i] = -s * P[2 * i] + c * P[2 * i + 1];
    g[2 * D + 3 + i] = tr[i];
  }
}

}  // namespace

template <int M, bool kRotational, bool kAllRows>
void SwimmerModel::fused_quadrature(const double* b, Workspace& ws, CentreSums& centre) const {
  constexpr int D = 3 + M;
  constexpr int kRows = kAllRows ? D : 3;
  const double mu0 = mu_[0], mu1 = mu_[1], mu2 = mu_[2];
  double f[D * D] = {};
  double bb[M];
  for (int i = 0; i < M; ++i) bb[i] = b[i];
  const double mu[3] = {mu0, mu1, mu2};
  auto accumulate = [&](const double* g, double w) {
    accumulate_outer<D, kRows, kRotational>(f, g, w, mu);
  };
  double px = 0.0, py = 0.0, P[2 * M] = {};
  double cx = 0.0, cy = 0.0, mt = 0.0, dc[2 * M] = {};
  auto build = [&](double c, double s, const double* tr, double* g) {
    build_node_rows<M>(c, s, px, py, P, tr, g);
  };
  double gprev[3 * D], gcur[3 * D], gmid[3 * D];
  double cprev = 1.0, sprev = 0.0, thprev = 0.0;
  const double* trprev = nullptr;
  const int nodes = node_count();
  for (int n = 0; n < nodes; ++n) {
    const double* tm = &Th_m[n * M];
    double thm = 0.0;
    for (int i = 0; i < M; ++i) thm += tm[i] * bb[i];
    const double cm = std::cos(thm), sm = std::sin(thm);
    const double left = n > 0 ? h_[n - 1] : 0.0, right = n + 1 < nodes ? h_[n] : 0.0;
    if (n > 0) {
      // Trapezoidal step of the backbone and of its shape derivative, as in kinematics().
      const double half = left / 2.0, ox = px, oy = py;
      px += half * (cprev + cm);
      py += half * (sprev + sm);
      cx += half * (ox + px);
      cy += half * (oy + py);
      mt += half * (thprev + thm);
      for (int i = 0; i < M; ++i) {
        const double qx = P[2 * i], qy = P[2 * i + 1];
        P[2 * i] += half * (-sprev * trprev[i] - sm * tm[i]);
        P[2 * i + 1] += half * (cprev * trprev[i] + cm * tm[i]);
        dc[2 * i] += half * (qx + P[2 * i]);
        dc[2 * i + 1] += half * (qy + P[2 * i + 1]);
      }
    }
    build(cm, sm, tm, gcur);
    if (n > 0) {
      for (int q = 0; q < 3 * D; ++q) gmid[q] = 0.5 * (gprev[q] + gcur[q]);
      accumulate(gmid, 4.0 * left / 6.0);
    }
    if (!jump_[n]) {
      accumulate(gcur, (left + right) / 6.0);
      for (int q = 0; q < 3 * D; ++q) gprev[q] = gcur[q];
      cprev = cm, sprev = sm, thprev = thm, trprev = tm;
    } else {
      accumulate(gcur, left / 6.0);
      const double* tp = &Th_p[n * M];
      double thp = 0.0;
      for (int i = 0; i < M; ++i) thp += tp[i] * bb[i];
      const double cp = std::cos(thp), sp = std::sin(thp);
      build(cp, sp, tp, gprev);
      accumulate(gprev, right / 6.0);
      cprev = cp, sprev = sp, thprev = thp, trprev = tp;
    }
  }
  for (int c = 0; c < D; ++c)
    for (int a = 0; a < D; ++a) ws.full(a, c) = a <= c ? f[c * D + a] : 0.0;
  centre.cx = cx;
  centre.cy = cy;
  centre.mean_theta = mt;
  centre.rate.resize(2, M);
  for (int i = 0; i < M; ++i) centre.rate(0, i) = dc[2 * i], centre.rate(1, i) = dc[2 * i + 1];
}

LocalQuantities SwimmerModel::evaluate(const Eigen::VectorXd& b, Need need) const {
  if (b.size() != m_)
    throw std::invalid_argument("shape vector size does not match the mode count");
  auto ws = make_workspace();
  LocalQuantities out;
  evaluate(b.data(), need, out, ws);
  return out;
}

BodyShape SwimmerModel::shape(const Eigen::VectorXd& b) const {
  if (b.size() != m_)
    throw std::invalid_argument("shape vector size does not match the mode count");
  auto ws = make_workspace();
  LocalQuantities lq;
  evaluate_generic(b.data(), Need::Connection, lq, ws);  // fills the node positions too
  BodyShape out;
  out.s = s_;
  for (int n = 0; n < node_count(); ++n) out.point.emplace_back(ws.px[n], ws.py[n]);
  out.theta_before = ws.th_m;
  out.theta_after = ws.th_p;
  out.reported_frame = lq.reported_frame;
  return out;
}

Matrix3X SwimmerModel::connection_field(const Eigen::VectorXd& b) const {
  auto ws = make_workspace();
  LocalQuantities lq;
  evaluate_generic(b.data(), Need::Connection, lq, ws);  // fills the node positions too
  const int nodes = node_count();
  // J^T mu J per piece (same quadrature as evaluate), then suffix sums from the head.
  auto jmat = [&](double th, double px, double py) {
    const double c = std::cos(th), s = std::sin(th);
    Eigen::Matrix3d j;
    j << c, s, s * px - c * py, -s, c, c * px + s * py, 0, 0, 1;
    return j;
  };
  std::vector<Eigen::Matrix3d> suffix(nodes, Eigen::Matrix3d::Zero());
  std::vector<Eigen::Vector2d> csuffix(nodes,
                                       Eigen::Vector2d::Zero());  // integral of p from s to 1
  for (int n = nodes - 2; n >= 0; --n) {
    const Eigen::Matrix3d ja = jmat(ws.th_p[n], ws.px[n], ws.py[n]);
    const Eigen::Matrix3d jb = jmat(ws.th_m[n + 1], ws.px[n + 1], ws.py[n + 1]);
    const Eigen::Matrix3d jm = 0.5 * (ja + jb);
    const auto mu = mu_.asDiagonal();
    suffix[n] = suffix[n + 1] + h_[n] / 6.0 *
                                    (ja.transpose() * mu * ja + jb.transpose() * mu * jb +
                                     4.0 * jm.transpose() * mu * jm);
    csuffix[n] = csuffix[n + 1] +
                 h_[n] / 2.0 * Eigen::Vector2d(ws.px[n] + ws.px[n + 1], ws.py[n] + ws.py[n + 1]);
  }
  // The suffix sum from the tail is the whole body's Mff.
  const Eigen::Matrix3d mff_inv = suffix[0].inverse();
  const Eigen::Matrix3d ad_inv = lq.reported_frame.inverse().adjoint();
  const double c = std::cos(lq.reported_frame.theta()), s = std::sin(lq.reported_frame.theta());
  Eigen::Matrix2d rt;
  rt << c, s, -s, c;
  Matrix3X field(3, nodes);
  for (int n = 0; n < nodes; ++n) {
    // A unit curvature rate at s_n turns everything head-side about the point p(s_n).
    const Eigen::Vector3d pivot(ws.py[n], -ws.px[n], 1.0);  // Ad_{g(s)} e_3 in the tail frame
    const Eigen::Vector3d tail = -mff_inv * suffix[n] * pivot;
    const double len = 1.0 - s_[n];
    // Centroid rate: integral over s' > s of perp(p(s') - p(s)).
    const Eigen::Vector2d rel = csuffix[n] - len * Eigen::Vector2d(ws.px[n], ws.py[n]);
    const Eigen::Vector2d dc(-rel.y(), rel.x());
    field.col(n) = ad_inv * tail;
    field.col(n).head<2>() += rt * dc;
    field(2, n) += len;
  }
  return field;
}

Matrix3X SwimmerModel::local_velocities(const Eigen::VectorXd& b,
                                        const Eigen::VectorXd& bdot) const {
  if (b.size() != m_ || bdot.size() != m_)
    throw std::invalid_argument("shape vector size does not match the mode count");
  auto ws = make_workspace();
  LocalQuantities lq;
  evaluate_generic(b.data(), Need::Connection, lq, ws);
  Eigen::VectorXd z(3 + m_);
  z << lq.tail_connection * bdot, bdot;
  Matrix3X out(3, node_count());
  std::vector<double> g(3 * (3 + m_));
  for (int n = 0; n < node_count(); ++n) {
    node_row_block(n, true, ws, g.data());
    out.col(n) =
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            g.data(), 3, 3 + m_) *
        z;
  }
  return out;
}

ShapeDirection SwimmerModel::shape_direction(int k) const {
  ShapeDirection d;
  for (int n = 0; n < node_count(); ++n) {
    d.theta_before.push_back(Th_m[n * m_ + k]);
    d.theta_after.push_back(Th_p[n * m_ + k]);
  }
  return d;
}

LocalDerivative SwimmerModel::derivative(const Eigen::VectorXd& b, const ShapeDirection& dir,
                                         Need need) const {
  return derivatives(b, {dir}, need).front();
}

std::vector<LocalDerivative> SwimmerModel::derivatives(const Eigen::VectorXd& b,
                                                       const std::vector<ShapeDirection>& dirs,
                                                       Need need, LocalQuantities* base) const {
  if (b.size() != m_)
    throw std::invalid_argument("shape vector size does not match the mode count");
  auto ws = make_workspace();
  kinematics(b.data(), false, ws);
  std::vector<NodeTangent> tangents;
  for (const auto& dir : dirs) tangents.push_back(tangent_of(dir, ws));
  CentreSums centre;
  const bool metric = need != Need::Connection;
  // One pass over the body serves every direction.
  generic_quadrature(tangents, metric ? 3 + m_ : 3, ws, centre);
  LocalQuantities lq;
  finish(metric ? Need::Metric : Need::Connection, centre, lq, ws);
  const Eigen::Matrix3d mff = ws.full.topLeftCorner<3, 3>();
  const Eigen::Matrix3d mff_inv = mff.inverse();
  const Matrix3X x = -lq.tail_connection;
  const double th = centre.mean_theta, c = std::cos(th), s = std::sin(th);
  Eigen::Matrix2d rt, drt;  // R^T and its derivative in theta
  rt << c, s, -s, c;
  drt << -s, c, -c, -s;
  const Eigen::Vector2d q(centre.cy, -centre.cx);
  Eigen::Matrix3d ad = Eigen::Matrix3d::Zero();
  ad.topLeftCorner<2, 2>() = rt;
  ad.topRightCorner<2, 1>() = -rt * q;
  ad(2, 2) = 1.0;
  std::vector<LocalDerivative> result;
  for (std::size_t t = 0; t < tangents.size(); ++t) {
    symmetrise(ws.dfull[t]);
    const Eigen::MatrixXd& df = ws.dfull[t];
    // Tail connection A_t = -X, X = Mff^-1 Mfb: dX = Mff^-1 (dMfb - dMff X).
    const Matrix3X da_tail = -(mff_inv * (df.topRightCorner(3, m_) - df.topLeftCorner<3, 3>() * x));
    // Reported frame g_c = (c, theta_c): A = Ad_{g_c^-1} A_t + [R(theta_c)^T dc/db; dtheta_c/db].
    const CentreSums dc = centre_of(tangents[t]);
    const Eigen::Vector2d dq(dc.cy, -dc.cx);
    Eigen::Matrix3d dad = Eigen::Matrix3d::Zero();
    dad.topLeftCorner<2, 2>() = drt * dc.mean_theta;
    dad.topRightCorner<2, 1>() = -(drt * dc.mean_theta * q + rt * dq);
    LocalDerivative out;
    out.connection = dad * lq.tail_connection + ad * da_tail;
    out.connection.topRows<2>() += drt * dc.mean_theta * centre.rate + rt * dc.rate;
    out.connection.row(2) += dc.theta_rate;
    if (metric) {
      const Eigen::MatrixXd t1 = df.topRightCorner(3, m_).transpose() * x;
      out.metric = df.bottomRightCorner(m_, m_) - t1 - t1.transpose() +
                   x.transpose() * df.topLeftCorner<3, 3>() * x;
    }
    result.push_back(std::move(out));
  }
  if (base) *base = std::move(lq);
  return result;
}

}  // namespace swimbench::optimizer
