#include "swimbench/optimizer/design_variables.hpp"

#include <stdexcept>

namespace swimbench::optimizer {

DesignVariables::DesignVariables(GaitFile start, std::vector<bool> free_modes)
    : start_(std::move(start)) {
  const int m = static_cast<int>(start_.modes.size());
  if (static_cast<int>(free_modes.size()) != m || static_cast<int>(start_.gait.size()) != m)
    throw std::invalid_argument("design variables: mode, gait and free-mode counts differ");
  for (int i = 0; i < m; ++i) {
    const bool free = free_modes[i];
    if (free && start_.modes[i].type() != ModeType::Spline)
      throw std::invalid_argument("only spline modes have control points to optimise");
    mode_offset_.push_back(size_);
    mode_length_.push_back(free ? static_cast<int>(start_.modes[i].control_points().size()) : 0);
    size_ += mode_length_.back();
  }
  for (int i = 0; i < m; ++i) {
    gait_offset_.push_back(size_);
    size_ += static_cast<int>(start_.gait[i].size());
  }
}

Eigen::VectorXd DesignVariables::initial() const {
  Eigen::VectorXd x(size_);
  for (std::size_t i = 0; i < start_.modes.size(); ++i) {
    const auto& cp = start_.modes[i].control_points();
    for (int j = 0; j < mode_length_[i]; ++j) x(mode_offset_[i] + j) = cp[j];
    for (std::size_t j = 0; j < start_.gait[i].size(); ++j)
      x(gait_offset_[i] + static_cast<int>(j)) = start_.gait[i][j];
  }
  return x;
}

GaitFile DesignVariables::to_file(const Eigen::VectorXd& x) const {
  if (x.size() != size_) throw std::invalid_argument("design variables: wrong vector size");
  GaitFile f = start_;
  for (std::size_t i = 0; i < f.modes.size(); ++i) {
    if (mode_length_[i] > 0) {
      std::vector<double> cp(x.data() + mode_offset_[i],
                             x.data() + mode_offset_[i] + mode_length_[i]);
      f.modes[i] = ShapeMode::spline(std::move(cp));
    }
    for (std::size_t j = 0; j < f.gait[i].size(); ++j)
      f.gait[i][j] = x(gait_offset_[i] + static_cast<int>(j));
  }
  return f;
}

}  // namespace swimbench::optimizer
