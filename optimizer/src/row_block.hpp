#pragma once
// The 3 x (3+m) map (row-major) from [xi_tail; bdot] to the local body velocity [v_t, v_n, omega]
// of the frame at one node: [Ad_{g^-1}, shape part], for a frame at angle (c, s) = (cos, sin)
// theta and point (px, py), with the point's shape derivatives dpx, dpy and the modes'
// tangent-angle profiles `profile` there (m each). On any number type: the forward model uses
// doubles, the reverse pass also dual numbers.
namespace swimbench::optimizer::detail {

template <class T>
void row_block(int m, const double* profile, T c, T s, T px, T py, const T* dpx, const T* dpy,
               T* g) {
  const int d = 3 + m;
  T* r0 = g;
  T* r1 = g + d;
  T* r2 = g + 2 * d;
  r0[0] = c, r1[0] = -s, r2[0] = 0.0;
  r0[1] = s, r1[1] = c, r2[1] = 0.0;
  r0[2] = s * px - c * py, r1[2] = c * px + s * py, r2[2] = 1.0;
  for (int i = 0; i < m; ++i) {
    r0[3 + i] = c * dpx[i] + s * dpy[i];
    r1[3 + i] = c * dpy[i] - s * dpx[i];
    r2[3 + i] = profile[i];
  }
}

}  // namespace swimbench::optimizer::detail
