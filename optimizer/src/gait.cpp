#include "swimbench/optimizer/gait.hpp"

#include <algorithm>
#include <cmath>

namespace swimbench::optimizer {

Gait::Gait(const std::vector<std::vector<double>>& control_points) {
  variables_.reserve(control_points.size());
  for (const auto& row : control_points) variables_.emplace_back(row);
}

void Gait::sample(double t, double* b, double* bdot, double* bddot) const {
  for (int i = 0; i < size(); ++i) {
    const auto s = variables_[i].sample(t);
    b[i] = s.value;
    bdot[i] = s.rate;
    if (bddot) bddot[i] = s.acceleration;
  }
}

Eigen::VectorXd Gait::shape(double t) const {
  Eigen::VectorXd b(size());
  for (int i = 0; i < size(); ++i) b(i) = variables_[i].value(t);
  return b;
}

std::vector<double> Gait::breakpoints() const {
  std::vector<double> t = {0.0, 1.0};
  for (const auto& v : variables_) {
    const int n = static_cast<int>(v.values().size());
    for (int j = 1; j < n; ++j) t.push_back(static_cast<double>(j) / n);
  }
  std::sort(t.begin(), t.end());
  t.erase(
      std::unique(t.begin(), t.end(), [](double a, double b) { return std::abs(a - b) < 1e-14; }),
      t.end());
  return t;
}

std::vector<std::vector<double>> Gait::control_points() const {
  std::vector<std::vector<double>> out;
  for (const auto& v : variables_) out.push_back(v.values());
  return out;
}

}  // namespace swimbench::optimizer
