#pragma once
// What the exact gradients share: the gait's periodic cardinal splines (the rate and acceleration
// of b_i with respect to one of its control points) and the directions of the free mode control
// points.
#include <map>
#include <vector>

#include "swimbench/optimizer/cubic_spline.hpp"
#include "swimbench/optimizer/design_variables.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::optimizer::detail {

// The periodic cardinal splines of a row of n control points: B_j(t), its rate and acceleration.
class GaitBasis {
 public:
  PeriodicCubicSpline::Sample at(int n, int j, double t) {
    auto& row = splines_[n];
    if (row.empty())
      for (int k = 0; k < n; ++k) {
        std::vector<double> e(n, 0.0);
        e[k] = 1.0;
        row.emplace_back(e);
      }
    return row[j].sample(t);
  }

 private:
  std::map<int, std::vector<PeriodicCubicSpline>> splines_;
};

// The directions of every free mode control point: (mode, point, direction).
struct ModePoint {
  int mode, point, index;
  ShapeMode basis;
};

inline std::vector<ModePoint> mode_points(const DesignVariables& vars) {
  std::vector<ModePoint> out;
  for (int i = 0; i < static_cast<int>(vars.start().modes.size()); ++i)
    for (int j = 0; j < vars.mode_length(i); ++j) {
      std::vector<double> e(vars.mode_length(i), 0.0);
      e[j] = 1.0;
      out.push_back({i, j, vars.mode_offset(i) + j, ShapeMode::spline(e)});
    }
  return out;
}

}  // namespace swimbench::optimizer::detail
