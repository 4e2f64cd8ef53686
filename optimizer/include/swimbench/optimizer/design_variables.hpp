#pragma once
// The decision variables of a design-and-gait optimisation: the control points of the free
// shape modes (the design), then every shape variable's periodic control points (the gait).
#include <Eigen/Core>
#include <vector>

#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::optimizer {

class DesignVariables {
 public:
  // `free_modes[i]` marks mode i's control points as decision variables (spline modes only).
  DesignVariables(GaitFile start, std::vector<bool> free_modes);

  int size() const { return size_; }
  Eigen::VectorXd initial() const;
  GaitFile to_file(const Eigen::VectorXd& x) const;
  // Offset and length of mode i's control points in x (length 0 when the mode is fixed).
  int mode_offset(int i) const { return mode_offset_[i]; }
  int mode_length(int i) const { return mode_length_[i]; }
  int gait_offset(int i) const { return gait_offset_[i]; }
  const GaitFile& start() const { return start_; }

 private:
  GaitFile start_;
  std::vector<int> mode_offset_, mode_length_, gait_offset_;
  int size_ = 0;
};

}  // namespace swimbench::optimizer
