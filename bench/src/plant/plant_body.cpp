#include "swimbench/bench/plant/plant_body.hpp"

#include <algorithm>

namespace swimbench::bench {

double PlantBody::wall_clearance(const Tank& tank) const {
  double d = 1e300;
  for (const auto& p : backbone(50)) {
    d = std::min({d, p.x - tank.x_min, tank.x_max - p.x, p.y - tank.y_min, tank.y_max - p.y});
  }
  return d;
}

}  // namespace swimbench::bench
