#include "swimbench/optimizer/shape_mode.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace swimbench::optimizer {

ShapeMode ShapeMode::spline(std::vector<double> control_points) {
  ShapeMode m;
  m.type_ = ModeType::Spline;
  m.spline_.emplace(std::move(control_points));
  return m;
}

ShapeMode ShapeMode::joint(double s0) {
  if (!(s0 > 0.0 && s0 < 1.0))
    throw std::invalid_argument("a joint must sit strictly inside (0, 1)");
  ShapeMode m;
  m.type_ = ModeType::Joint;
  m.joint_s_ = s0;
  return m;
}

ShapeMode ShapeMode::fourier(int wavenumber, FourierPhase phase) {
  if (wavenumber < 1) throw std::invalid_argument("a fourier mode needs a wavenumber >= 1");
  ShapeMode m;
  m.type_ = ModeType::Fourier;
  m.wavenumber_ = wavenumber;
  m.phase_ = phase;
  return m;
}

double ShapeMode::curvature(double s) const {
  switch (type_) {
    case ModeType::Spline:
      return spline_->value(s);
    case ModeType::Joint:
      return 0.0;
    case ModeType::Fourier: {
      const double w = 2.0 * std::numbers::pi * wavenumber_;
      return phase_ == FourierPhase::Cos ? std::cos(w * s) : std::sin(w * s);
    }
  }
  return 0.0;
}

double ShapeMode::tangent_angle(double s, bool right_limit) const {
  switch (type_) {
    case ModeType::Spline:
      return spline_->integral(s);
    case ModeType::Joint:
      return (s > joint_s_ || (s == joint_s_ && right_limit)) ? 1.0 : 0.0;
    case ModeType::Fourier: {
      const double w = 2.0 * std::numbers::pi * wavenumber_;
      return phase_ == FourierPhase::Cos ? std::sin(w * s) / w : (1.0 - std::cos(w * s)) / w;
    }
  }
  return 0.0;
}

std::optional<double> ShapeMode::joint_position() const {
  if (type_ == ModeType::Joint) return joint_s_;
  return std::nullopt;
}

const std::vector<double>& ShapeMode::control_points() const {
  static const std::vector<double> none;
  return spline_ ? spline_->values() : none;
}

std::string ShapeMode::describe() const {
  std::ostringstream os;
  switch (type_) {
    case ModeType::Spline:
      os << "spline(" << spline_->values().size() << " points)";
      break;
    case ModeType::Joint:
      os << "joint(s=" << joint_s_ << ")";
      break;
    case ModeType::Fourier:
      os << "fourier(k=" << wavenumber_ << ", " << (phase_ == FourierPhase::Cos ? "cos" : "sin")
         << ")";
      break;
  }
  return os.str();
}

Design unit_spline_modes(int n) {
  Design d;
  for (int i = 0; i < n; ++i) {
    std::vector<double> e(n, 0.0);
    e[i] = 1.0;
    d.push_back(ShapeMode::spline(std::move(e)));
  }
  return d;
}

}  // namespace swimbench::optimizer
