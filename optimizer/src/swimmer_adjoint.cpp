// The reverse (adjoint) pass of the swimmer model: the gradient, with respect to a change of the
// tangent-angle field, of one scalar that the forward derivative (derivatives()) would give for
// one direction at a time. The co-optimisation needs such scalars for tens of directions (every
// mode control point) at every time sample; the forward pass costs one body quadrature per
// direction, this one about one quadrature per scalar.
//
// The chain it runs backwards: direction -> node angles, positions and shape derivatives
// (the trapezoidal backbone recursion) -> the row blocks G of every node side -> the
// pulled-back metric F = sum_q w_q G_q' mu G_q (quadrature points q, mid points averaging two
// blocks) and the reported frame -> the connection A = Ad(g_c^-1) (-Mff^-1 Mfb) + centre terms
// and the reduced metric M = Z' F Z with Z = [-Mff^-1 Mfb; I].
//   lambda . (dA bdot):  the F part is -u~' dF z with u = Mff^-1 Ad' lambda, z = [A_t bdot; bdot]
//   v' dM w:             (Z v)' dF (Z w)
// and <S/2, dF> = sum_q w_q <mu G_q S, dG_q> for symmetric S, which is low rank in both cases.
// The arithmetic is in body_adjoint.hpp, on doubles or on dual numbers: the latter give the
// pass's exact rate of change as the body moves in shape space (second derivatives of M).
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "body_adjoint.hpp"
#include "dual_number.hpp"
#include "swimbench/optimizer/swimmer_model.hpp"

namespace swimbench::optimizer {

namespace {
using detail::AdjointSeed;
using detail::BodyState;
using detail::Dual;
using detail::Sensitivity;

ShapeSensitivity to_public(Sensitivity<double>&& s) {
  ShapeSensitivity o;
  o.theta_before = std::move(s.theta_before);
  o.theta_after = std::move(s.theta_after);
  o.profile_before = std::move(s.profile_before);
  o.profile_after = std::move(s.profile_after);
  return o;
}

// The value and the rate parts of a dual sensitivity.
void split(const Sensitivity<Dual>& s, ShapeSensitivity& value, ShapeSensitivity& rate) {
  auto part = [](const std::vector<Dual>& in, std::vector<double>& v, std::vector<double>& d) {
    v.resize(in.size());
    d.resize(in.size());
    for (std::size_t k = 0; k < in.size(); ++k) v[k] = in[k].v, d[k] = in[k].d;
  };
  part(s.theta_before, value.theta_before, rate.theta_before);
  part(s.theta_after, value.theta_after, rate.theta_after);
  part(s.profile_before, value.profile_before, rate.profile_before);
  part(s.profile_after, value.profile_after, rate.profile_after);
}

// Scratch for one thread: the body state and the pass's adjoints, reused from call to call.
template <class T>
struct Scratch {
  BodyState<T> body;
  std::vector<T> sp, sP;
};
template <class T>
Scratch<T>& scratch() {
  thread_local Scratch<T> s;
  return s;
}
}  // namespace

double ShapeSensitivity::dot(const ShapeDirection& d) const {
  double sum = 0.0;
  for (std::size_t n = 0; n < theta_before.size(); ++n)
    sum += theta_before[n] * d.theta_before[n] + theta_after[n] * d.theta_after[n];
  if (!d.profile_before.empty())
    for (std::size_t k = 0; k < profile_before.size(); ++k)
      sum += profile_before[k] * d.profile_before[k] + profile_after[k] * d.profile_after[k];
  return sum;
}

void ShapeSensitivity::mode_weights(int mode, double b_mode, double scale,
                                    std::vector<double>& before, std::vector<double>& after) const {
  const std::size_t nodes = theta_before.size();
  const std::size_t m = nodes > 0 ? profile_before.size() / nodes : 0;
  before.resize(nodes, 0.0);
  after.resize(nodes, 0.0);
  for (std::size_t n = 0; n < nodes; ++n) {
    before[n] += scale * (theta_before[n] * b_mode + profile_before[n * m + mode]);
    after[n] += scale * (theta_after[n] * b_mode + profile_after[n * m + mode]);
  }
}

void ShapeSensitivity::angle_weights(double scale, std::vector<double>& before,
                                     std::vector<double>& after) const {
  before.resize(theta_before.size(), 0.0);
  after.resize(theta_after.size(), 0.0);
  for (std::size_t n = 0; n < theta_before.size(); ++n) {
    before[n] += scale * theta_before[n];
    after[n] += scale * theta_after[n];
  }
}

void SwimmerModel::body_geometry(detail::BodyGeometry& g) const {
  g.m = m_;
  g.nodes = node_count();
  g.theta_m = Th_m.data();
  g.theta_p = Th_p.data();
  g.h = h_.data();
  g.jump = &jump_;
  for (int r = 0; r < 3; ++r) g.mu[r] = mu_[r];
}

void SwimmerModel::reverse_base(const double* b, Need need, LocalQuantities& lq, CentreSums& centre,
                                Workspace& ws) const {
  detail::BodyGeometry geo;
  body_geometry(geo);
  auto& st = scratch<double>().body;
  const int d = 3 + m_;
  detail::prepare_body<double>(geo, b, need == Need::Connection ? 3 : d, st);
  ws.full.resize(d, d);
  for (int c = 0; c < d; ++c)
    for (int a = 0; a < d; ++a) ws.full(a, c) = a <= c ? st.f[c * d + a] : 0.0;
  centre = CentreSums{};
  centre.cx = st.cx;
  centre.cy = st.cy;
  centre.mean_theta = st.mean_theta;
  centre.rate.resize(2, m_);
  for (int i = 0; i < m_; ++i)
    centre.rate(0, i) = st.rate[2 * i], centre.rate(1, i) = st.rate[2 * i + 1];
  finish(need, centre, lq, ws);
}

std::vector<ShapeSensitivity> SwimmerModel::connection_sensitivities(
    const double* b, const double* bdot, const std::vector<Eigen::Vector3d>& lambda, Workspace& ws,
    LocalQuantities* base) const {
  LocalQuantities lq;
  CentreSums centre;
  reverse_base(b, Need::Connection, lq, centre, ws);
  const Eigen::Matrix3d mff = ws.full.topLeftCorner<3, 3>();
  const int d = 3 + m_;
  Eigen::Map<const Eigen::VectorXd> bd(bdot, m_);
  const double th = centre.mean_theta, c = std::cos(th), s = std::sin(th);
  Eigen::Matrix2d rt, drt;
  rt << c, s, -s, c;
  drt << -s, c, -c, -s;
  const Eigen::Vector2d q(centre.cy, -centre.cx);
  Eigen::Matrix3d ad = Eigen::Matrix3d::Zero();  // Ad of the reported frame's inverse
  ad.topLeftCorner<2, 2>() = rt;
  ad.topRightCorner<2, 1>() = -rt * q;
  ad(2, 2) = 1.0;
  const Eigen::Vector3d a = lq.tail_connection * bd;  // tail-frame body velocity
  Eigen::VectorXd z(d);
  z << a, bd;
  const Eigen::Vector2d rate_bd = centre.rate * bd;
  const auto mff_ldlt = mff.ldlt();
  detail::BodyGeometry geo;
  body_geometry(geo);
  auto& sc = scratch<double>();
  std::vector<ShapeSensitivity> out;
  AdjointSeed<double> seed;
  seed.rank = 2;
  seed.rate.resize(2 * m_);
  seed.theta_rate.resize(m_);
  Sensitivity<double> sens;
  for (const Eigen::Vector3d& l : lambda) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(d);
    u.head<3>() = mff_ldlt.solve(ad.transpose() * l);
    seed.p.assign(u.data(), u.data() + d);  // S = -(u z' + z u')
    seed.p.insert(seed.p.end(), z.data(), z.data() + d);
    seed.q.clear();
    for (int k = 0; k < d; ++k) seed.q.push_back(-z(k));
    for (int k = 0; k < d; ++k) seed.q.push_back(-u(k));
    const Eigen::Vector2d l01 = l.head<2>();
    seed.mean_theta = l01.dot(drt * (a.head<2>() - q * a(2) + rate_bd));
    const Eigen::Vector2d v = -a(2) * (rt.transpose() * l01);  // on dq = (dcy, -dcx)
    seed.cy = v(0);
    seed.cx = -v(1);
    const Eigen::Vector2d rl = rt.transpose() * l01;
    for (int i = 0; i < m_; ++i) {
      seed.rate[2 * i] = rl(0) * bd(i);
      seed.rate[2 * i + 1] = rl(1) * bd(i);
      seed.theta_rate[i] = l(2) * bd(i);
    }
    detail::reverse_body<double>(geo, sc.body, seed, sens, sc.sp, sc.sP);
    out.push_back(to_public(std::move(sens)));
  }
  if (base) *base = std::move(lq);
  return out;
}

ShapeSensitivity SwimmerModel::metric_sensitivity(const double* b, const Eigen::VectorXd& v,
                                                  const Eigen::VectorXd& w, Workspace& ws,
                                                  LocalQuantities* base) const {
  if (v.size() != m_ || w.size() != m_)
    throw std::invalid_argument("a metric sensitivity needs two vectors of the mode count");
  LocalQuantities lq;
  CentreSums centre;
  // The seed needs only Mff^-1 Mfb; the metric itself only when asked for.
  reverse_base(b, base ? Need::Metric : Need::Connection, lq, centre, ws);
  // v' dM w = <dF, (Z v)(Z w)'> with Z = [-Mff^-1 Mfb; I].
  const int d = 3 + m_;
  Eigen::VectorXd zv(d), zw(d);
  zv << lq.tail_connection * v, v;
  zw << lq.tail_connection * w, w;
  AdjointSeed<double> seed;
  seed.rank = 2;
  seed.p.assign(zv.data(), zv.data() + d);
  seed.p.insert(seed.p.end(), zw.data(), zw.data() + d);
  seed.q.assign(zw.data(), zw.data() + d);
  seed.q.insert(seed.q.end(), zv.data(), zv.data() + d);
  detail::BodyGeometry geo;
  body_geometry(geo);
  auto& sc = scratch<double>();
  Sensitivity<double> sens;
  detail::reverse_body<double>(geo, sc.body, seed, sens, sc.sp, sc.sP);
  if (base) *base = std::move(lq);
  return to_public(std::move(sens));
}

void SwimmerModel::metric_sensitivity_rate(const double* b, const Eigen::VectorXd& along,
                                           const Eigen::VectorXd& v, const Eigen::VectorXd& w,
                                           ShapeSensitivity& value, ShapeSensitivity& rate) const {
  if (along.size() != m_ || v.size() != m_ || w.size() != m_)
    throw std::invalid_argument("a metric sensitivity needs vectors of the mode count");
  detail::BodyGeometry geo;
  body_geometry(geo);
  auto& sc = scratch<Dual>();
  std::vector<Dual> bd(m_);
  for (int i = 0; i < m_; ++i) bd[i] = Dual(b[i], along(i));
  detail::prepare_body<Dual>(geo, bd.data(), 3, sc.body);  // only Mff and Mfb are needed
  const std::vector<Dual> z = detail::metric_reduction(geo, sc.body);
  const int d = 3 + m_;
  AdjointSeed<Dual> seed;
  seed.rank = 2;
  seed.p.assign(2 * d, Dual(0.0));
  seed.q.assign(2 * d, Dual(0.0));
  for (int r = 0; r < d; ++r) {
    Dual zv = 0.0, zw = 0.0;
    for (int i = 0; i < m_; ++i) {
      zv += v(i) * z[i * d + r];
      zw += w(i) * z[i * d + r];
    }
    seed.p[r] = zv, seed.p[d + r] = zw;
    seed.q[r] = zw, seed.q[d + r] = zv;
  }
  Sensitivity<Dual> sens;
  detail::reverse_body<Dual>(geo, sc.body, seed, sens, sc.sp, sc.sP);
  split(sens, value, rate);
}

}  // namespace swimbench::optimizer
