#include "swimbench/bench/plant/actuator_map.hpp"

#include <stdexcept>

namespace swimbench::bench {

ActuatorMap::ActuatorMap(optimizer::Design shapes, std::vector<double> gains, int samples)
    : shapes_(std::move(shapes)) {
  if (shapes_.empty() || gains.size() != shapes_.size()) {
    throw std::invalid_argument("actuator map: one gain per actuator shape");
  }
  for (const auto& m : shapes_) {
    if (m.joint_position())
      throw std::invalid_argument("actuator map: an actuator cannot be a joint");
  }
  basis_.resize(samples, static_cast<Eigen::Index>(shapes_.size()));
  for (int j = 0; j < samples; ++j) {
    // Midpoints of equal pieces, so both ends weigh like the rest.
    const double s = (j + 0.5) / samples;
    s_.push_back(s);
    for (std::size_t k = 0; k < shapes_.size(); ++k) {
      basis_(j, static_cast<Eigen::Index>(k)) = gains[k] * shapes_[k].curvature(s);
    }
  }
  pinv_ = basis_.completeOrthogonalDecomposition().pseudoInverse();
}

Eigen::VectorXd ActuatorMap::wanted(const optimizer::Design& modes,
                                    const Eigen::VectorXd& b) const {
  Eigen::VectorXd k = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(s_.size()));
  for (std::size_t j = 0; j < s_.size(); ++j) {
    for (std::size_t i = 0; i < modes.size(); ++i) {
      k[static_cast<Eigen::Index>(j)] +=
          modes[i].curvature(s_[j]) * b[static_cast<Eigen::Index>(i)];
    }
  }
  return k;
}

std::vector<double> ActuatorMap::setpoints(const optimizer::Design& modes,
                                           const Eigen::VectorXd& b) const {
  const Eigen::VectorXd u = pinv_ * wanted(modes, b);
  return {u.data(), u.data() + u.size()};
}

double ActuatorMap::residual(const optimizer::Design& modes, const Eigen::VectorXd& b) const {
  const Eigen::VectorXd k = wanted(modes, b);
  return std::sqrt((basis_ * (pinv_ * k) - k).squaredNorm() / static_cast<double>(k.size()));
}

}  // namespace swimbench::bench
