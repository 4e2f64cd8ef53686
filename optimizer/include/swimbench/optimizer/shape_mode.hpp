#pragma once
// Shape modes: the bending patterns the actuators encode (the design). The curvature field is
// kappa(s, t) = sum_i kappa_i(s) b_i(t); s = 0 is the tail, s = 1 the head (conventions.md).
#include <optional>
#include <string>
#include <vector>

#include "swimbench/optimizer/cubic_spline.hpp"

namespace swimbench::optimizer {

enum class ModeType { Spline, Joint, Fourier };
enum class FourierPhase { Cos, Sin };

class ShapeMode {
 public:
  // Natural cubic spline through control points at j/(n-1).
  static ShapeMode spline(std::vector<double> control_points);
  // A revolute joint at s0 in (0, 1): kappa = delta(s - s0).
  static ShapeMode joint(double s0);
  // cos(2 pi k s) or sin(2 pi k s), k >= 1.
  static ShapeMode fourier(int wavenumber, FourierPhase phase);

  ModeType type() const { return type_; }
  // Curvature at s per unit shape variable; a joint has no smooth part (returns 0).
  double curvature(double s) const;
  // Tangent angle gained from the tail to s per unit shape variable. For a joint, the
  // right limit (after the jump) is returned when s == s0 and right_limit is true.
  double tangent_angle(double s, bool right_limit = true) const;
  // Where a joint sits; empty for smooth modes.
  std::optional<double> joint_position() const;

  const std::vector<double>& control_points() const;
  int wavenumber() const { return wavenumber_; }
  FourierPhase phase() const { return phase_; }
  std::string describe() const;

 private:
  ShapeMode() = default;
  ModeType type_ = ModeType::Spline;
  std::optional<NaturalCubicSpline> spline_;
  double joint_s_ = 0.0;
  int wavenumber_ = 0;
  FourierPhase phase_ = FourierPhase::Cos;
};

using Design = std::vector<ShapeMode>;

// The paper's infinitely flexible swimmer: n spline modes whose control points are the unit
// vectors e_1..e_n.
Design unit_spline_modes(int n);

}  // namespace swimbench::optimizer
