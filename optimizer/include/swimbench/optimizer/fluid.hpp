#pragma once
// The fluid regime and its local metric per unit length (conventions.md).
#include <Eigen/Core>
#include <string>

namespace swimbench::optimizer {

enum class Regime { Low, High };

struct FluidModel {
  Regime re = Regime::Low;
  double drag_ratio = 2.0;     // low Re: normal over tangential drag coefficient
  double slenderness = 100.0;  // high Re: L / r

  // Diagonal of the local metric on [v_tangent, v_normal, omega]. Low Re: the drag
  // coefficients; high Re: Lighthill's body plus added mass scaled so rho pi r^2 = 1.
  Eigen::Vector3d local_metric() const {
    if (re == Regime::Low) return {1.0, drag_ratio, 0.0};
    const double r = 1.0 / slenderness;
    return {1.0, 2.0, r * r / 4.0};
  }
  std::string name() const { return re == Regime::Low ? "low" : "high"; }
};

}  // namespace swimbench::optimizer
