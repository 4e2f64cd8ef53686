#pragma once
// A number carrying its first-order change along one direction (forward-mode differentiation).
// The reverse pass runs on it where the high-Re cost needs that pass's own rate of change as the
// body moves in shape space: exact, where differences of two passes would lose half the digits.
#include <cmath>

namespace swimbench::optimizer::detail {

struct Dual {
  double v = 0.0;  // value
  double d = 0.0;  // its derivative along the direction
  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: a constant is a dual with no change
  Dual(double value, double change) : v(value), d(change) {}
  Dual& operator+=(Dual o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Dual& operator-=(Dual o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  Dual& operator*=(Dual o) {
    d = d * o.v + v * o.d;
    v *= o.v;
    return *this;
  }
  Dual& operator*=(double k) {
    v *= k;
    d *= k;
    return *this;
  }
};

inline Dual operator-(Dual a) {
  return {-a.v, -a.d};
}
inline Dual operator+(Dual a, Dual b) {
  return {a.v + b.v, a.d + b.d};
}
inline Dual operator-(Dual a, Dual b) {
  return {a.v - b.v, a.d - b.d};
}
inline Dual operator*(Dual a, Dual b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d};
}
inline Dual operator*(double k, Dual a) {
  return {k * a.v, k * a.d};
}
inline Dual operator*(Dual a, double k) {
  return {k * a.v, k * a.d};
}
inline Dual operator/(Dual a, Dual b) {
  return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
}
inline Dual operator/(double k, Dual b) {
  return {k / b.v, -k * b.d / (b.v * b.v)};
}
inline Dual sin(Dual a) {
  return {std::sin(a.v), std::cos(a.v) * a.d};
}
inline Dual cos(Dual a) {
  return {std::cos(a.v), -std::sin(a.v) * a.d};
}

}  // namespace swimbench::optimizer::detail
