#include "swimbench/optimizer/self_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swimbench::optimizer {

SelfCollision self_collision(const SwimmerModel& model, const Gait& gait,
                             const SelfCollisionOptions& o) {
  // Body points evenly spaced in arclength, interpolated along the backbone polyline.
  std::vector<double> gaps;
  double min_d = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector2d> pts(o.body_points);
  for (int j = 0; j < o.time_samples; ++j) {
    const auto shape = model.shape(gait.shape(static_cast<double>(j) / o.time_samples));
    std::size_t seg = 0;
    for (int k = 0; k < o.body_points; ++k) {
      const double s = static_cast<double>(k) / (o.body_points - 1);
      while (seg + 2 < shape.s.size() && shape.s[seg + 1] < s) ++seg;
      const double u = (s - shape.s[seg]) / (shape.s[seg + 1] - shape.s[seg]);
      pts[k] = (1.0 - u) * shape.point[seg] + u * shape.point[seg + 1];
    }
    for (int a = 0; a < o.body_points; ++a)
      for (int b = a + 1; b < o.body_points; ++b) {
        if (static_cast<double>(b - a) / (o.body_points - 1) < o.min_separation) continue;
        const double d = (pts[a] - pts[b]).norm();
        min_d = std::min(min_d, d);
        gaps.push_back(o.clearance - d);
      }
  }
  // Kreisselmeier-Steinhauser smooth maximum, shifted for stability.
  const double top = *std::max_element(gaps.begin(), gaps.end());
  double sum = 0.0;
  for (const double g : gaps) sum += std::exp(o.sharpness * (g - top));
  return {min_d, top + std::log(sum) / o.sharpness};
}

}  // namespace swimbench::optimizer
