#include "swimbench/optimizer/curvature_field.hpp"

#include <stdexcept>

namespace swimbench::optimizer {

Eigen::MatrixXd curvature_field(const GaitFile& f, int ns, int nt) {
  const Gait gait = f.make_gait();
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(nt, ns);
  for (int r = 0; r < nt; ++r) {
    const Eigen::VectorXd b = gait.shape(static_cast<double>(r) / nt);
    for (int j = 0; j < ns; ++j) {
      const double s = static_cast<double>(j) / (ns - 1);
      for (std::size_t i = 0; i < f.modes.size(); ++i)
        k(r, j) += f.modes[i].curvature(s) * b(static_cast<int>(i));
    }
  }
  return k;
}

double normalised_mse(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  if (a.rows() != ref.rows() || a.cols() != ref.cols())
    throw std::invalid_argument("fields of different sizes");
  return (a - ref).squaredNorm() / ref.squaredNorm();
}

}  // namespace swimbench::optimizer
