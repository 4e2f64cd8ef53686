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
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "swimbench/optimizer/swimmer_model.hpp"

namespace swimbench::optimizer {

namespace {

// The row blocks of a body and what the two hot loops below need of it.
struct Blocks {
  const double* g;  // per node, tail side then head side, 3 x d row-major each
  const double* h;  // their weighted sums (prepare_reverse)
  const double *cos_m, *sin_m, *cos_p, *sin_p;
  const std::vector<bool>& jump;
  int nodes, m;
  const double* mu;
};

// Calls run(std::integral_constant<int, D>) with D = d for the small sizes (1 to 5 modes) and
// D = 0 (size at run time) otherwise: the inner loops are the reverse pass's cost.
template <class Run>
void with_size(int d, Run&& run) {
  switch (d) {
    case 4:
      return run(std::integral_constant<int, 4>{});
    case 5:
      return run(std::integral_constant<int, 5>{});
    case 6:
      return run(std::integral_constant<int, 6>{});
    case 7:
      return run(std::integral_constant<int, 7>{});
    case 8:
      return run(std::integral_constant<int, 8>{});
    default:
      return run(std::integral_constant<int, 0>{});
  }
}

// Upper triangle (rows < `rows`) of F = sum over blocks of G' mu H, column-major d x d.
template <int D>
void pulled_back_metric(const Blocks& b, int rows, double* __restrict f) {
  const int d = D > 0 ? D : 3 + b.m, blk = 3 * d;
  for (int n = 0; n < b.nodes; ++n)
    for (int side = 0; side < (b.jump[n] ? 2 : 1); ++side) {
      const double* __restrict g = b.g + (2 * n + side) * blk;
      const double* __restrict h = b.h + (2 * n + side) * blk;
      for (int r = 0; r < 3; ++r) {
        if (b.mu[r] == 0.0) continue;
        for (int c = 0; c < d; ++c) {
          const double x = b.mu[r] * h[r * d + c];
          const int top = c < rows ? c : rows - 1;
          for (int a = 0; a <= top; ++a) f[c * d + a] += g[r * d + a] * x;
        }
      }
    }
}

// Per block, Gamma = mu H S with S = P Q' (rank columns), then tangent_row_block() read
// backwards: turning the frame (rows 0 and 1 trade places), moving the point, the shape
// derivatives and the profiles. Adds to the angle and profile sensitivities and to the
// adjoints of the positions (sp, x and y per node) and shape derivatives (sP, per node and mode).
template <int D>
void block_adjoints(const Blocks& b, const double* __restrict P, const double* __restrict Q,
                    int rank, ShapeSensitivity& o, double* __restrict sp, double* __restrict sP) {
  const int m = b.m, d = D > 0 ? D : 3 + m, blk = 3 * d;
  double gamma[3 * (D > 0 ? D : 64)];
  for (int n = 0; n < b.nodes; ++n)
    for (int side = 0; side < (b.jump[n] ? 2 : 1); ++side) {
      const double* __restrict h = b.h + (2 * n + side) * blk;
      const double* __restrict g = b.g + (2 * n + side) * blk;
      for (int r = 0; r < 3; ++r) {
        double* row = gamma + r * d;
        for (int c = 0; c < d; ++c) row[c] = 0.0;
        if (b.mu[r] == 0.0) continue;
        for (int k = 0; k < rank; ++k) {
          double x = 0.0;
          for (int a = 0; a < d; ++a) x += h[r * d + a] * P[k * d + a];
          x *= b.mu[r];
          for (int c = 0; c < d; ++c) row[c] += x * Q[k * d + c];
        }
      }
      const double* g0 = gamma;
      const double* g1 = g0 + d;
      const double* g2 = g1 + d;
      const bool after = side == 1;
      const double c = after ? b.cos_p[n] : b.cos_m[n], s = after ? b.sin_p[n] : b.sin_m[n];
      double turn = 0.0;
      for (int col = 0; col < d; ++col) turn += g0[col] * g[d + col] - g1[col] * g[col];
      (after ? o.theta_after : o.theta_before)[n] += turn;
      sp[2 * n] += g0[2] * s + g1[2] * c;
      sp[2 * n + 1] += -g0[2] * c + g1[2] * s;
      double* profile = (after ? o.profile_after : o.profile_before).data() + n * m;
      double* dp = sP + 2 * n * m;
      for (int i = 0; i < d - 3; ++i) {
        dp[2 * i] += g0[3 + i] * c - g1[3 + i] * s;
        dp[2 * i + 1] += g0[3 + i] * s + g1[3 + i] * c;
        profile[i] += g2[3 + i];
      }
    }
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

void SwimmerModel::prepare_reverse(const double* b, Need need, LocalQuantities& out,
                                   CentreSums& centre, Workspace& ws) const {
  kinematics(b, false, ws);
  const int nodes = node_count(), d = 3 + m_, blk = 3 * d;
  // Blocks: node n's tail side at 2n, head side at 2n + 1 (filled at joints only; elsewhere the
  // forward quadrature uses the tail-side block for both, and so does this pass).
  ws.blocks.resize(static_cast<std::size_t>(2 * nodes * blk));  // written before read
  ws.weighted.assign(ws.blocks.size(), 0.0);
  double* G = ws.blocks.data();
  double* H = ws.weighted.data();
  auto head_side = [&](int n) { return (2 * n + (jump_[n] ? 1 : 0)) * blk; };
  for (int n = 0; n < nodes; ++n) {
    node_row_block(n, false, ws, G + 2 * n * blk);
    if (jump_[n]) node_row_block(n, true, ws, G + (2 * n + 1) * blk);
  }
  // H per block: the quadrature weights of every point it takes part in, times that point's G
  // (a mid point's G is the mean of two blocks and its weight is shared between them). Then
  // F = sum_q w_q G_q' mu G_q = sum over blocks of G' mu H.
  for (int n = 0; n < nodes; ++n) {
    const double left = n > 0 ? h_[n - 1] : 0.0, right = n + 1 < nodes ? h_[n] : 0.0;
    const int cur = 2 * n * blk;
    if (n > 0) {
      const int prev = head_side(n - 1);
      const double w = 0.5 * (4.0 * left / 6.0);
      for (int q = 0; q < blk; ++q) {
        const double mid = 0.5 * (G[prev + q] + G[cur + q]);
        H[prev + q] += w * mid;
        H[cur + q] += w * mid;
      }
    }
    if (!jump_[n]) {
      for (int q = 0; q < blk; ++q) H[cur + q] += (left + right) / 6.0 * G[cur + q];
    } else {
      const int after = (2 * n + 1) * blk;
      for (int q = 0; q < blk; ++q) {
        H[cur + q] += left / 6.0 * G[cur + q];
        H[after + q] += right / 6.0 * G[after + q];
      }
    }
  }
  const int rows = need == Need::Connection ? 3 : d;
  ws.full.setZero(d, d);
  const Blocks view{
      G,     H,  ws.cos_m.data(), ws.sin_m.data(), ws.cos_p.data(), ws.sin_p.data(), jump_,
      nodes, m_, mu_.data()};
  with_size(d, [&](auto size) { pulled_back_metric<size()>(view, rows, ws.full.data()); });
  // Reported frame: centroid and mean tangent angle, and the centroid's shape rate.
  centre = CentreSums{};
  centre.rate.setZero(2, m_);
  for (int n = 0; n + 1 < nodes; ++n) {
    const double half = h_[n] / 2.0;
    centre.cx += half * (ws.px[n] + ws.px[n + 1]);
    centre.cy += half * (ws.py[n] + ws.py[n + 1]);
    centre.mean_theta += half * (ws.th_p[n] + ws.th_m[n + 1]);
    for (int i = 0; i < m_; ++i) {
      centre.rate(0, i) += half * (ws.dpx[n * m_ + i] + ws.dpx[(n + 1) * m_ + i]);
      centre.rate(1, i) += half * (ws.dpy[n * m_ + i] + ws.dpy[(n + 1) * m_ + i]);
    }
  }
  finish(need, centre, out, ws);
}

void SwimmerModel::reverse_pass(const std::vector<AdjointSeed>& seeds, Workspace& ws,
                                std::vector<ShapeSensitivity>& out) const {
  const int nodes = node_count(), d = 3 + m_;
  const double* G = ws.blocks.data();
  const double* H = ws.weighted.data();
  out.resize(seeds.size());
  ws.adj_p.resize(2 * nodes);
  ws.adj_dp.resize(2 * nodes * m_);
  if (m_ > 61) throw std::invalid_argument("the reverse pass takes at most 61 modes");
  const Blocks view{
      G,     H,  ws.cos_m.data(), ws.sin_m.data(), ws.cos_p.data(), ws.sin_p.data(), jump_,
      nodes, m_, mu_.data()};
  for (std::size_t j = 0; j < seeds.size(); ++j) {
    const AdjointSeed& seed = seeds[j];
    ShapeSensitivity& o = out[j];
    o.theta_before.assign(nodes, 0.0);
    o.theta_after.assign(nodes, 0.0);
    o.profile_before.assign(nodes * m_, 0.0);
    o.profile_after.assign(nodes * m_, 0.0);
    // Adjoints of the node positions (x, y) and of their shape derivatives (x, y per mode).
    double* sp = ws.adj_p.data();
    double* sP = ws.adj_dp.data();
    std::fill(ws.adj_p.begin(), ws.adj_p.end(), 0.0);
    std::fill(ws.adj_dp.begin(), ws.adj_dp.end(), 0.0);
    const int rank = static_cast<int>(seed.p.cols());
    with_size(d, [&](auto size) {
      block_adjoints<size()>(view, seed.p.data(), seed.q.data(), rank, o, sp, sP);
    });
    // The reported frame: centroid, mean angle and their shape rates by the trapezoid.
    const bool rate = seed.rate.cols() == m_, theta_rate = seed.theta_rate.size() == m_;
    for (int n = 0; n + 1 < nodes; ++n) {
      const double half = h_[n] / 2.0;
      for (int e : {n, n + 1}) {
        sp[2 * e] += half * seed.cx;
        sp[2 * e + 1] += half * seed.cy;
        for (int i = 0; rate && i < m_; ++i) {
          sP[(e * m_ + i) * 2] += half * seed.rate(0, i);
          sP[(e * m_ + i) * 2 + 1] += half * seed.rate(1, i);
        }
      }
      o.theta_after[n] += half * seed.mean_theta;
      o.theta_before[n + 1] += half * seed.mean_theta;
      for (int i = 0; theta_rate && i < m_; ++i) {
        o.profile_after[n * m_ + i] += half * seed.theta_rate(i);
        o.profile_before[(n + 1) * m_ + i] += half * seed.theta_rate(i);
      }
    }
    // The backbone recursion, from the head: each step's increments feel every later node, so
    // the step from n to n + 1 sees the suffix sums from n + 1.
    for (int n = nodes - 1; n >= 1; --n) {
      sp[2 * (n - 1)] += sp[2 * n];
      sp[2 * (n - 1) + 1] += sp[2 * n + 1];
      for (int i = 0; i < 2 * m_; ++i) sP[2 * (n - 1) * m_ + i] += sP[2 * n * m_ + i];
    }
    for (int n = 0; n + 1 < nodes; ++n) {
      const double half = h_[n] / 2.0;
      const double ca = ws.cos_p[n], sa = ws.sin_p[n], cb = ws.cos_m[n + 1], sb = ws.sin_m[n + 1];
      const double ax = sp[2 * (n + 1)], ay = sp[2 * (n + 1) + 1];
      double da = -sa * ax + ca * ay, db = -sb * ax + cb * ay;
      const double* dp = sP + 2 * (n + 1) * m_;
      for (int i = 0; i < m_; ++i) {
        const double qx = dp[2 * i], qy = dp[2 * i + 1];
        const double ta = Th_p[n * m_ + i], tb = Th_m[(n + 1) * m_ + i];
        da += ta * (-ca * qx - sa * qy);
        db += tb * (-cb * qx - sb * qy);
        o.profile_after[n * m_ + i] += half * (-sa * qx + ca * qy);
        o.profile_before[(n + 1) * m_ + i] += half * (-sb * qx + cb * qy);
      }
      o.theta_after[n] += half * da;
      o.theta_before[n + 1] += half * db;
    }
  }
}

std::vector<ShapeSensitivity> SwimmerModel::connection_sensitivities(
    const double* b, const double* bdot, const std::vector<Eigen::Vector3d>& lambda, Workspace& ws,
    LocalQuantities* base) const {
  LocalQuantities lq;
  CentreSums centre;
  prepare_reverse(b, Need::Connection, lq, centre, ws);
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
  std::vector<AdjointSeed> seeds(lambda.size());
  for (std::size_t k = 0; k < lambda.size(); ++k) {
    const Eigen::Vector3d& l = lambda[k];
    Eigen::VectorXd u = Eigen::VectorXd::Zero(d);
    u.head<3>() = mff_ldlt.solve(ad.transpose() * l);
    AdjointSeed& seed = seeds[k];
    seed.p.resize(d, 2);  // S = -(u z' + z u')
    seed.q.resize(d, 2);
    seed.p << u, z;
    seed.q << -z, -u;
    const Eigen::Vector2d l01 = l.head<2>();
    seed.mean_theta = l01.dot(drt * (a.head<2>() - q * a(2) + rate_bd));
    const Eigen::Vector2d v = -a(2) * (rt.transpose() * l01);  // on dq = (dcy, -dcx)
    seed.cy = v(0);
    seed.cx = -v(1);
    seed.rate = (rt.transpose() * l01) * bd.transpose();
    seed.theta_rate = l(2) * bd.transpose();
  }
  std::vector<ShapeSensitivity> out;
  reverse_pass(seeds, ws, out);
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
  prepare_reverse(b, base ? Need::Metric : Need::Connection, lq, centre, ws);
  // v' dM w = <dF, (Z v)(Z w)'> with Z = [-Mff^-1 Mfb; I].
  const int d = 3 + m_;
  Eigen::VectorXd zv(d), zw(d);
  zv << lq.tail_connection * v, v;
  zw << lq.tail_connection * w, w;
  std::vector<AdjointSeed> seeds(1);
  seeds[0].p.resize(d, 2);
  seeds[0].q.resize(d, 2);
  seeds[0].p << zv, zw;
  seeds[0].q << zw, zv;
  std::vector<ShapeSensitivity> out;
  reverse_pass(seeds, ws, out);
  if (base) *base = std::move(lq);
  return std::move(out.front());
}

}  // namespace swimbench::optimizer
