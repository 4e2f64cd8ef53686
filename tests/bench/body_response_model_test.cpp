// The linear beam behind the next build's design, against what a beam must do whatever the fit:
// the slow and the stiff limits, the sperm-number scaling, head-tail symmetry, convergence in
// links; and the fit finding a body it was given.
#include <gtest/gtest.h>

#include <cmath>

#include "swimbench/bench/trial/body_response_model.hpp"

namespace swimbench::bench {
namespace {

constexpr int kPoints = 21;

Eigen::VectorXd bump_at(double centre, double width) {
  Eigen::VectorXd k(kPoints);
  for (int j = 0; j < kPoints; ++j) {
    const double u = (static_cast<double>(j) / (kPoints - 1) - centre) / width;
    k(j) = std::abs(u) < 1 ? 9.0 * 0.5 * (1 + std::cos(M_PI * u)) : 0.0;
  }
  return k;
}

BodyResponseParameters uniform(double b) {
  BodyResponseParameters p;
  p.stiffness = {b, b, b};
  return p;
}

double relative(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  return (a - b).norm() / b.norm();
}

TEST(BodyResponseModel, SlowlyOrStiffTheBodyTakesItsPreferredCurvature) {
  const Eigen::VectorXd k0 = bump_at(0.4, 0.3);
  const Eigen::VectorXcd target = k0.cast<std::complex<double>>();
  // Sperm number (w / b)^(1/4): 0.03 when slow, 0.2 when stiff; 8 is a soft body.
  EXPECT_LT(relative(body_curvature_response(uniform(0.01), 1e-8, k0), target), 1e-4);
  EXPECT_LT(relative(body_curvature_response(uniform(1e3), 2 * M_PI, k0), target), 1e-2);
  EXPECT_GT(relative(body_curvature_response(uniform(2 * M_PI / 4096), 2 * M_PI, k0), target), 0.3);
}

TEST(BodyResponseModel, TheSoftBodyLagsMoreTheSofterItIs) {
  const Eigen::VectorXd k0 = bump_at(0.5, 0.5);
  const Eigen::VectorXcd target = k0.cast<std::complex<double>>();
  double last = 0.0;
  for (double sp : {1.0, 2.0, 4.0, 8.0}) {
    const double miss = relative(
        body_curvature_response(uniform(2 * M_PI / std::pow(sp, 4)), 2 * M_PI, k0), target);
    EXPECT_GT(miss, last) << "sperm number " << sp;
    last = miss;
  }
}

TEST(BodyResponseModel, OnlyFrequencyOverStiffnessMatters) {
  // (i w) y = -b y'''' + ...: scaling w and b together leaves the curvature unchanged.
  const Eigen::VectorXd k0 = bump_at(0.3, 0.25);
  const Eigen::VectorXcd a = body_curvature_response(uniform(0.004), 2 * M_PI, k0);
  const Eigen::VectorXcd b = body_curvature_response(uniform(0.04), 20 * M_PI, k0);
  EXPECT_LT(relative(b, a), 1e-9);
}

TEST(BodyResponseModel, AUniformBodyMirrorsHeadAndTail) {
  BodyResponseParameters p = uniform(0.003);
  p.damping_time = 0.01;
  p.inertia_time = 0.05;
  const Eigen::VectorXd k0 = bump_at(0.25, 0.2), mirrored = k0.reverse();
  const Eigen::VectorXcd a = body_curvature_response(p, 2 * M_PI, k0);
  const Eigen::VectorXcd b = body_curvature_response(p, 2 * M_PI, mirrored);
  EXPECT_LT(relative(b.reverse().eval(), a), 1e-9);
  // A tapered one does not.
  p.stiffness = {0.001, 0.003, 0.01};
  EXPECT_GT(relative(body_curvature_response(p, 2 * M_PI, mirrored).reverse().eval(),
                     body_curvature_response(p, 2 * M_PI, k0)),
            0.05);
}

TEST(BodyResponseModel, ConvergesAsTheLinksShrink) {
  BodyResponseParameters p = uniform(2 * M_PI / std::pow(6.0, 4));
  const Eigen::VectorXd k0 = bump_at(0.5, 0.3);
  const Eigen::VectorXcd fine = body_curvature_response(p, 2 * M_PI, k0, 256);
  const double e16 = relative(body_curvature_response(p, 2 * M_PI, k0, 16), fine);
  const double e32 = relative(body_curvature_response(p, 2 * M_PI, k0, 32), fine);
  const double e64 = relative(body_curvature_response(p, 2 * M_PI, k0, 64), fine);
  EXPECT_LT(e32, e16);
  EXPECT_LT(e64, e32);
  EXPECT_LT(e32, 0.03);
}

TEST(BodyResponseModel, TheFitFindsTheBodyItWasGiven) {
  BodyResponseParameters truth;
  truth.stiffness = {0.0015, 0.004, 0.01};
  truth.damping_time = 0.004;
  truth.dead_time = 0.02;
  truth.time_constant = 0.06;
  Eigen::MatrixXd f(kPoints, 3);
  f << bump_at(1.0 / 6, 1.0 / 3), bump_at(0.5, 1.0 / 3), bump_at(5.0 / 6, 1.0 / 3);
  FrequencyResponse like;
  like.period_s = 1.0;
  like.identified = {true, true, true};
  like.gain.assign(3, Eigen::MatrixXcd::Zero(kPoints, 3));
  FrequencyResponse r = predicted_response(truth, f, 1.0, like);
  const std::vector<double> gains{1.1, 0.95, 0.9};
  for (auto& g : r.gain)
    for (int i = 0; i < 3; ++i) g.col(i) *= gains[static_cast<std::size_t>(i)];
  const BodyResponseFit fit = fit_body_response(r, f);
  EXPECT_LT(fit.relative_residual, 0.01);
  EXPECT_NEAR(fit.params.sperm_number(2 * M_PI), truth.sperm_number(2 * M_PI),
              0.05 * truth.sperm_number(2 * M_PI));
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(fit.params.gains[static_cast<std::size_t>(i)], gains[static_cast<std::size_t>(i)],
                0.05);
  EXPECT_THROW(fit_body_response(r, f.leftCols(2)), IdentificationError);
}

}  // namespace
}  // namespace swimbench::bench
