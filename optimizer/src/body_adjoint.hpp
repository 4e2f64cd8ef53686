#pragma once
// The reverse pass's arithmetic on any number type (double; Dual for the pass's own rate of
// change): the kinematics, row blocks, their weighted sums and the pulled-back metric at one
// shape, then the pass for one seed. SwimmerModel wraps it (swimmer_adjoint.cpp), which says what
// the pass computes and why.
#include <cmath>
#include <type_traits>
#include <vector>

#include "row_block.hpp"

namespace swimbench::optimizer::detail {

// What the pass needs of the model: the modes' tangent-angle profiles at the nodes (node-major,
// n * m + i, tail and head side), the piece lengths, the joints and the local drag metric.
struct BodyGeometry {
  int m = 0, nodes = 0;
  const double* theta_m = nullptr;
  const double* theta_p = nullptr;
  const double* h = nullptr;
  const std::vector<bool>* jump = nullptr;
  double mu[3] = {0.0, 0.0, 0.0};
};

template <class T>
struct BodyState {
  std::vector<T> th_m, th_p, cos_m, sin_m, cos_p, sin_p, px, py;
  std::vector<T> dpx, dpy;  // d position / d b_i, node-major
  std::vector<T> g, h;      // row blocks (3 x d row-major), two per node, and their weighted sums
  std::vector<T> f;         // pulled-back metric, d x d column-major, upper triangle
  T cx{}, cy{}, mean_theta{};
  std::vector<T> rate;  // the centroid's shape rate, rate[2 i + r]
};

template <class T>
struct AdjointSeed {
  std::vector<T> p, q;  // S = p q' (d x rank each, column-major), symmetric as a whole
  int rank = 0;
  T cx{}, cy{}, mean_theta{};       // weights on the reported frame's change
  std::vector<T> rate, theta_rate;  // on the centroid rate (rate[2 i + r]) and mean-angle rate
};

template <class T>
struct Sensitivity {
  std::vector<T> theta_before, theta_after, profile_before, profile_after;
};

// Calls run(std::integral_constant<int, D>) with D = d for the small sizes (1 to 5 modes) and
// D = 0 (size at run time) otherwise: the inner loops are the pass's cost.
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

// Upper triangle (rows < `rows`) of F = sum over blocks of G' mu H.
template <class T, int D>
void pulled_back_metric(const BodyGeometry& geo, int rows, BodyState<T>& st) {
  const int d = D > 0 ? D : 3 + geo.m, blk = 3 * d;
  T* f = st.f.data();
  for (int n = 0; n < geo.nodes; ++n)
    for (int side = 0; side < ((*geo.jump)[n] ? 2 : 1); ++side) {
      const T* g = st.g.data() + (2 * n + side) * blk;
      const T* h = st.h.data() + (2 * n + side) * blk;
      for (int r = 0; r < 3; ++r) {
        if (geo.mu[r] == 0.0) continue;
        for (int c = 0; c < d; ++c) {
          const T x = geo.mu[r] * h[r * d + c];
          const int top = c < rows ? c : rows - 1;
          for (int a = 0; a <= top; ++a) f[c * d + a] += g[r * d + a] * x;
        }
      }
    }
}

// Kinematics at shape b: each node's tangent angles (both sides), the trapezoidal backbone and
// its shape derivative.
template <class T>
void body_kinematics(const BodyGeometry& geo, const T* b, BodyState<T>& st) {
  using std::cos;
  using std::sin;
  const int m = geo.m, nodes = geo.nodes;
  const std::vector<bool>& jump = *geo.jump;
  for (auto* v : {&st.th_m, &st.th_p, &st.cos_m, &st.sin_m, &st.cos_p, &st.sin_p, &st.px, &st.py})
    v->resize(nodes);
  st.dpx.resize(nodes * m);
  st.dpy.resize(nodes * m);
  for (int n = 0; n < nodes; ++n) {
    T tm = 0.0, tp = 0.0;
    for (int i = 0; i < m; ++i) {
      tm += geo.theta_m[n * m + i] * b[i];
      tp += geo.theta_p[n * m + i] * b[i];
    }
    st.th_m[n] = tm;
    st.th_p[n] = tp;
    st.cos_m[n] = cos(tm);
    st.sin_m[n] = sin(tm);
    st.cos_p[n] = jump[n] ? cos(tp) : st.cos_m[n];
    st.sin_p[n] = jump[n] ? sin(tp) : st.sin_m[n];
  }
  st.px[0] = st.py[0] = 0.0;
  for (int i = 0; i < m; ++i) st.dpx[i] = st.dpy[i] = 0.0;
  for (int n = 0; n + 1 < nodes; ++n) {
    const double half = geo.h[n] / 2.0;
    const T ca = st.cos_p[n], sa = st.sin_p[n], cb = st.cos_m[n + 1], sb = st.sin_m[n + 1];
    st.px[n + 1] = st.px[n] + half * (ca + cb);
    st.py[n + 1] = st.py[n] + half * (sa + sb);
    for (int i = 0; i < m; ++i) {
      const double ta = geo.theta_p[n * m + i], tb = geo.theta_m[(n + 1) * m + i];
      st.dpx[(n + 1) * m + i] = st.dpx[n * m + i] + half * (-(sa * ta) - sb * tb);
      st.dpy[(n + 1) * m + i] = st.dpy[n * m + i] + half * (ca * ta + cb * tb);
    }
  }
}

// Blocks: node n's tail side at 2n, head side at 2n + 1 (filled at joints only; elsewhere the
// quadrature uses the tail-side block for both). [Ad_{g^-1}, shape part] of the node's frame in
// G; in H the quadrature weights of every point the block takes part in times that point's G
// (a mid point's G is the mean of two blocks and its weight is shared).
template <class T>
void quadrature_blocks(const BodyGeometry& geo, BodyState<T>& st) {
  const int m = geo.m, nodes = geo.nodes, d = 3 + m, blk = 3 * d;
  const std::vector<bool>& jump = *geo.jump;
  st.g.resize(static_cast<std::size_t>(2 * nodes * blk));
  st.h.assign(st.g.size(), T(0.0));
  auto block = [&](int n, bool after, T* g) {
    const double* tr = after ? geo.theta_p + n * m : geo.theta_m + n * m;
    const T c = after ? st.cos_p[n] : st.cos_m[n], s = after ? st.sin_p[n] : st.sin_m[n];
    row_block(m, tr, c, s, st.px[n], st.py[n], &st.dpx[n * m], &st.dpy[n * m], g);
  };
  T* G = st.g.data();
  T* H = st.h.data();
  for (int n = 0; n < nodes; ++n) {
    block(n, false, G + 2 * n * blk);
    if (jump[n]) block(n, true, G + (2 * n + 1) * blk);
  }
  for (int n = 0; n < nodes; ++n) {
    const double left = n > 0 ? geo.h[n - 1] : 0.0, right = n + 1 < nodes ? geo.h[n] : 0.0;
    const int cur = 2 * n * blk;
    if (n > 0) {
      const int prev = (2 * (n - 1) + (jump[n - 1] ? 1 : 0)) * blk;
      const double w = 0.5 * (4.0 * left / 6.0);
      for (int q = 0; q < blk; ++q) {
        const T mid = 0.5 * (G[prev + q] + G[cur + q]);
        H[prev + q] += w * mid;
        H[cur + q] += w * mid;
      }
    }
    if (!jump[n]) {
      for (int q = 0; q < blk; ++q) H[cur + q] += (left + right) / 6.0 * G[cur + q];
    } else {
      const int after = (2 * n + 1) * blk;
      for (int q = 0; q < blk; ++q) {
        H[cur + q] += left / 6.0 * G[cur + q];
        H[after + q] += right / 6.0 * G[after + q];
      }
    }
  }
}

// Reported frame: centroid and mean tangent angle (trapezoid), the centroid's shape rate.
template <class T>
void reported_frame(const BodyGeometry& geo, BodyState<T>& st) {
  const int m = geo.m;
  st.cx = st.cy = st.mean_theta = 0.0;
  st.rate.assign(2 * m, T(0.0));
  for (int n = 0; n + 1 < geo.nodes; ++n) {
    const double half = geo.h[n] / 2.0;
    st.cx += half * (st.px[n] + st.px[n + 1]);
    st.cy += half * (st.py[n] + st.py[n + 1]);
    st.mean_theta += half * (st.th_p[n] + st.th_m[n + 1]);
    for (int i = 0; i < m; ++i) {
      st.rate[2 * i] += half * (st.dpx[n * m + i] + st.dpx[(n + 1) * m + i]);
      st.rate[2 * i + 1] += half * (st.dpy[n * m + i] + st.dpy[(n + 1) * m + i]);
    }
  }
}

// The body at shape b: kinematics, the row block of every node side and its quadrature weights,
// F = sum_q w_q G_q' mu G_q = sum over blocks of G' mu H, and the reported frame.
template <class T>
void prepare_body(const BodyGeometry& geo, const T* b, int rows, BodyState<T>& st) {
  const int d = 3 + geo.m;
  body_kinematics(geo, b, st);
  quadrature_blocks(geo, st);
  st.f.assign(static_cast<std::size_t>(d * d), T(0.0));
  with_size(d, [&](auto size) { pulled_back_metric<T, size()>(geo, rows, st); });
  reported_frame(geo, st);
}

// Per block, Gamma = mu H S with S = P Q', then the block's own change read backwards: turning
// the frame (rows 0 and 1 trade places), moving the point, the shape derivatives, the profiles.
template <class T, int D>
void block_adjoints(const BodyGeometry& geo, const BodyState<T>& st, const AdjointSeed<T>& seed,
                    Sensitivity<T>& o, T* sp, T* sP) {
  const int m = geo.m, d = D > 0 ? D : 3 + m, blk = 3 * d, rank = seed.rank;
  std::vector<T> gamma_store(D > 0 ? 0 : 3 * d);
  T gamma_fixed[3 * (D > 0 ? D : 1)];
  T* gamma = D > 0 ? gamma_fixed : gamma_store.data();
  const T* P = seed.p.data();
  const T* Q = seed.q.data();
  for (int n = 0; n < geo.nodes; ++n)
    for (int side = 0; side < ((*geo.jump)[n] ? 2 : 1); ++side) {
      const T* h = st.h.data() + (2 * n + side) * blk;
      const T* g = st.g.data() + (2 * n + side) * blk;
      for (int r = 0; r < 3; ++r) {
        T* row = gamma + r * d;
        for (int c = 0; c < d; ++c) row[c] = 0.0;
        if (geo.mu[r] == 0.0) continue;
        for (int k = 0; k < rank; ++k) {
          T x = 0.0;
          for (int a = 0; a < d; ++a) x += h[r * d + a] * P[k * d + a];
          x *= geo.mu[r];
          for (int c = 0; c < d; ++c) row[c] += x * Q[k * d + c];
        }
      }
      const T* g0 = gamma;
      const T* g1 = g0 + d;
      const T* g2 = g1 + d;
      const bool after = side == 1;
      const T c = after ? st.cos_p[n] : st.cos_m[n], s = after ? st.sin_p[n] : st.sin_m[n];
      T turn = 0.0;
      for (int col = 0; col < d; ++col) turn += g0[col] * g[d + col] - g1[col] * g[col];
      (after ? o.theta_after : o.theta_before)[n] += turn;
      sp[2 * n] += g0[2] * s + g1[2] * c;
      sp[2 * n + 1] += g1[2] * s - g0[2] * c;
      T* profile = (after ? o.profile_after : o.profile_before).data() + n * m;
      T* dp = sP + 2 * n * m;
      for (int i = 0; i < d - 3; ++i) {
        dp[2 * i] += g0[3 + i] * c - g1[3 + i] * s;
        dp[2 * i + 1] += g0[3 + i] * s + g1[3 + i] * c;
        profile[i] += g2[3 + i];
      }
    }
}

// The pass for one seed: the blocks, the reported frame's trapezoid weights, then the backbone
// recursion from the head (each step's increments feel every later node, so the step from n to
// n + 1 sees the suffix sums from n + 1). sp and sP are scratch (2 nodes and 2 nodes m).
template <class T>
void reverse_body(const BodyGeometry& geo, const BodyState<T>& st, const AdjointSeed<T>& seed,
                  Sensitivity<T>& o, std::vector<T>& sp_store, std::vector<T>& sP_store) {
  const int m = geo.m, nodes = geo.nodes, d = 3 + m;
  o.theta_before.assign(nodes, T(0.0));
  o.theta_after.assign(nodes, T(0.0));
  o.profile_before.assign(nodes * m, T(0.0));
  o.profile_after.assign(nodes * m, T(0.0));
  sp_store.assign(2 * nodes, T(0.0));
  sP_store.assign(2 * nodes * m, T(0.0));
  T* sp = sp_store.data();
  T* sP = sP_store.data();
  with_size(d, [&](auto size) { block_adjoints<T, size()>(geo, st, seed, o, sp, sP); });
  const bool rate = static_cast<int>(seed.rate.size()) == 2 * m,
             theta_rate = static_cast<int>(seed.theta_rate.size()) == m;
  for (int n = 0; n + 1 < nodes; ++n) {
    const double half = geo.h[n] / 2.0;
    for (int e : {n, n + 1}) {
      sp[2 * e] += half * seed.cx;
      sp[2 * e + 1] += half * seed.cy;
      for (int i = 0; rate && i < m; ++i) {
        sP[(e * m + i) * 2] += half * seed.rate[2 * i];
        sP[(e * m + i) * 2 + 1] += half * seed.rate[2 * i + 1];
      }
    }
    o.theta_after[n] += half * seed.mean_theta;
    o.theta_before[n + 1] += half * seed.mean_theta;
    for (int i = 0; theta_rate && i < m; ++i) {
      o.profile_after[n * m + i] += half * seed.theta_rate[i];
      o.profile_before[(n + 1) * m + i] += half * seed.theta_rate[i];
    }
  }
  for (int n = nodes - 1; n >= 1; --n) {
    sp[2 * (n - 1)] += sp[2 * n];
    sp[2 * (n - 1) + 1] += sp[2 * n + 1];
    for (int i = 0; i < 2 * m; ++i) sP[2 * (n - 1) * m + i] += sP[2 * n * m + i];
  }
  for (int n = 0; n + 1 < nodes; ++n) {
    const double half = geo.h[n] / 2.0;
    const T ca = st.cos_p[n], sa = st.sin_p[n], cb = st.cos_m[n + 1], sb = st.sin_m[n + 1];
    const T ax = sp[2 * (n + 1)], ay = sp[2 * (n + 1) + 1];
    T da = ca * ay - sa * ax, db = cb * ay - sb * ax;
    const T* dp = sP + 2 * (n + 1) * m;
    for (int i = 0; i < m; ++i) {
      const T qx = dp[2 * i], qy = dp[2 * i + 1];
      const double ta = geo.theta_p[n * m + i], tb = geo.theta_m[(n + 1) * m + i];
      da -= ta * (ca * qx + sa * qy);
      db -= tb * (cb * qx + sb * qy);
      o.profile_after[n * m + i] += half * (ca * qy - sa * qx);
      o.profile_before[(n + 1) * m + i] += half * (cb * qy - sb * qx);
    }
    o.theta_after[n] += half * da;
    o.theta_before[n + 1] += half * db;
  }
}

// Z = [-Mff^-1 Mfb; I] (d x m, column-major) from the pulled-back metric's upper triangle, with
// an explicit 3 x 3 inverse (no pivoting, no conjugation: valid for any number type).
template <class T>
std::vector<T> metric_reduction(const BodyGeometry& geo, const BodyState<T>& st) {
  const int m = geo.m, d = 3 + m;
  auto f = [&](int a, int c) { return a <= c ? st.f[c * d + a] : st.f[a * d + c]; };
  const T a00 = f(0, 0), a01 = f(0, 1), a02 = f(0, 2), a11 = f(1, 1), a12 = f(1, 2), a22 = f(2, 2);
  const T c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
  const T c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
  const T inv_det = 1.0 / (a00 * c00 + a01 * c01 + a02 * c02);
  const T inv[3][3] = {{c00 * inv_det, c01 * inv_det, c02 * inv_det},
                       {c01 * inv_det, c11 * inv_det, c12 * inv_det},
                       {c02 * inv_det, c12 * inv_det, c22 * inv_det}};
  std::vector<T> z(static_cast<std::size_t>(d * m), T(0.0));
  for (int i = 0; i < m; ++i) {
    for (int r = 0; r < 3; ++r) {
      T x = 0.0;
      for (int k = 0; k < 3; ++k) x += inv[r][k] * f(k, 3 + i);
      z[i * d + r] = -x;
    }
    z[i * d + 3 + i] = 1.0;
  }
  return z;
}

}  // namespace swimbench::optimizer::detail
