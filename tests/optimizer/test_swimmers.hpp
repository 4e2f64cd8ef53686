#pragma once
// Swimmers shared by the physics tests, built from conventions.md (not from the code's output).
#include <cmath>
#include <numbers>
#include <vector>

#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::optimizer::testing {

inline std::vector<std::vector<double>> circle_gait(double amplitude, int n = 10,
                                                    double phase = 0.0) {
  std::vector<std::vector<double>> rows(2);
  for (int j = 0; j < n; ++j) {
    const double t = 2.0 * std::numbers::pi * j / n + phase;
    rows[0].push_back(amplitude * std::cos(t));
    rows[1].push_back(amplitude * std::sin(t));
  }
  return rows;
}

inline Design serpenoid_modes() {
  return {ShapeMode::fourier(1, FourierPhase::Cos), ShapeMode::fourier(1, FourierPhase::Sin)};
}
inline Design three_link_modes() {
  return {ShapeMode::joint(1.0 / 3.0), ShapeMode::joint(2.0 / 3.0)};
}

// Two smooth spline modes with no special symmetry, for tests that must not lean on one.
inline Design two_spline_modes() {
  return {ShapeMode::spline({0.1, 0.5, 0.9, 1.0, 0.8, 0.3, -0.2, -0.6, -0.9, -1.0}),
          ShapeMode::spline({-0.4, 0.2, 0.7, 0.9, 0.6, 0.1, -0.5, -0.8, -0.7, -0.3})};
}

inline FluidModel low_re(double k = 2.0) {
  return {Regime::Low, k, 100.0};
}
inline FluidModel high_re(double slenderness = 100.0) {
  return {Regime::High, 2.0, slenderness};
}

}  // namespace swimbench::optimizer::testing
