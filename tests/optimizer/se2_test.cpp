#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "swimbench/optimizer/se2.hpp"

namespace swimbench::optimizer {
namespace {

Eigen::Matrix3d hat(const Twist& xi) {
  Eigen::Matrix3d m;
  m << 0, -xi.z(), xi.x(), xi.z(), 0, xi.y(), 0, 0, 0;
  return m;
}
Eigen::Matrix3d matrix(const SE2& g) {
  Eigen::Matrix3d m;
  m << std::cos(g.theta()), -std::sin(g.theta()), g.x(), std::sin(g.theta()), std::cos(g.theta()),
      g.y(), 0, 0, 1;
  return m;
}

TEST(SE2, ComposeAndInverseMatchHomogeneousMatrices) {
  const SE2 a(0.3, -1.2, 0.7), b(-0.5, 0.4, -2.1);
  EXPECT_TRUE(matrix(a * b).isApprox(matrix(a) * matrix(b), 1e-14));
  EXPECT_TRUE(matrix(a.inverse()).isApprox(matrix(a).inverse(), 1e-14));
}

TEST(SE2, ExpMatchesMatrixExponentialAndLogInvertsIt) {
  for (const Twist& xi : {Twist(0.4, -0.2, 1.3), Twist(1.0, 2.0, 1e-9), Twist(-0.3, 0.1, -2.5)}) {
    // Matrix exponential by a long Taylor series (the hat matrix is nilpotent-ish and small).
    Eigen::Matrix3d e = Eigen::Matrix3d::Identity(), term = Eigen::Matrix3d::Identity();
    for (int k = 1; k < 40; ++k) {
      term = term * hat(xi) / k;
      e += term;
    }
    EXPECT_TRUE(matrix(SE2::exp(xi)).isApprox(e, 1e-12));
    EXPECT_TRUE(SE2::exp(xi).log().isApprox(xi, 1e-9));
  }
}

TEST(SE2, AdjointConjugatesTwists) {
  const SE2 g(0.7, -0.3, 1.1);
  const Twist xi(0.2, -0.5, 0.9);
  const Eigen::Matrix3d conj = matrix(g) * hat(xi) * matrix(g).inverse();
  EXPECT_TRUE(hat(g.adjoint() * xi).isApprox(conj, 1e-13));
  // The co-adjoint preserves the pairing of wrenches with twists.
  const Eigen::Vector3d w(1.5, 0.2, -0.7);
  EXPECT_NEAR(w.dot(g.adjoint() * xi), (g.coadjoint() * w).dot(xi), 1e-13);
}

TEST(SE2, LieBracketIsTheMatrixCommutator) {
  const Twist a(0.3, 0.8, -1.2), b(-0.6, 0.1, 0.5);
  EXPECT_TRUE(hat(lie_bracket(a, b)).isApprox(hat(a) * hat(b) - hat(b) * hat(a), 1e-14));
}

}  // namespace
}  // namespace swimbench::optimizer
