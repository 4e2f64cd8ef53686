// The refinement search on objectives whose optimum is known, standing in for measured trials:
// it starts at the open-loop point, improves, never takes an invalid trial as a number, repeats
// itself exactly (what --resume relies on), and its subspace means what it says.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "swimbench/bench/trial/frequency_response.hpp"
#include "swimbench/bench/trial/gait_refiner.hpp"

namespace swimbench::bench {
namespace {

optimizer::GaitFile two_variable_gait() {
  optimizer::GaitFile f;
  f.modes = {optimizer::ShapeMode::spline({1, 1, 1, 1}),
             optimizer::ShapeMode::spline({0, 1, 0, 1})};
  for (int i = 0; i < 2; ++i) {
    std::vector<double> row;
    for (int k = 0; k < 10; ++k) row.push_back(std::cos(2 * M_PI * (k / 10.0 - 0.25 * i)));
    f.gait.push_back(row);
  }
  return f;
}

// A bowl with its top at scales (1.2, 0.9) and phase 0.05, swimming towards -x as the example.
RefineStep bowl(const std::vector<double>& p) {
  const double d = std::pow(p[0] - 1.2, 2) + std::pow(p[1] - 0.9, 2) + 4 * std::pow(p[2] - 0.05, 2);
  return {true, -(0.25 - d)};
}

TEST(GaitRefiner, StartsAtTheOpenLoopPointAndClimbs) {
  std::vector<std::vector<double>> asked;
  const RefineResult r = refine_gait(two_variable_gait(), 30, [&](const std::vector<double>& p) {
    asked.push_back(p);
    return bowl(p);
  });
  ASSERT_FALSE(asked.empty());
  EXPECT_EQ(asked[0], (std::vector<double>{1.0, 1.0, 0.0}));
  EXPECT_LE(r.trials, 30);
  // Towards -x: "better" is more negative.
  EXPECT_LT(r.best_efficiency, bowl(asked[0]).efficiency);
  EXPECT_NEAR(r.best[0], 1.2, 0.05);
  EXPECT_NEAR(r.best[1], 0.9, 0.05);
  EXPECT_NEAR(r.best[2], 0.05, 0.03);
}

TEST(GaitRefiner, AnInvalidTrialIsNeverTheBestAndTheSearchRepeatsItself) {
  auto with_hole = [](const std::vector<double>& p) {
    RefineStep s = bowl(p);
    if (p[0] > 1.1) s = {false, -99.0};  // an aborted trial's number must not be used
    return s;
  };
  std::vector<std::vector<double>> first, second;
  const RefineResult a = refine_gait(two_variable_gait(), 20, [&](const std::vector<double>& p) {
    first.push_back(p);
    return with_hole(p);
  });
  const RefineResult b = refine_gait(two_variable_gait(), 20, [&](const std::vector<double>& p) {
    second.push_back(p);
    return with_hole(p);
  });
  EXPECT_GT(a.best_efficiency, -1.0);
  EXPECT_LE(a.best[0], 1.1);
  EXPECT_EQ(first, second);
  EXPECT_EQ(a.best, b.best);
}

// Measurement noise that is a function of the point (so a repeated search sees the same trials).
double noise_at(const std::vector<double>& p, double sd) {
  const double h = std::sin(12.9898 * p[0] + 78.233 * p[1] + 37.719 * p[2]) * 43758.5453;
  return sd * 2 * (h - std::floor(h) - 0.5) * std::sqrt(3.0);  // uniform with this sd
}

TEST(GaitRefiner, BayesianSearchClimbsANoisyBowlWithFewTrials) {
  const double sd = 0.004;
  std::vector<std::vector<double>> asked;
  auto noisy = [&](const std::vector<double>& p) {
    asked.push_back(p);
    RefineStep s = bowl(p);
    s.efficiency += noise_at(p, sd);
    s.spread = sd;
    return s;
  };
  const RefineResult r = refine_gait_bayes(two_variable_gait(), 15, noisy);
  ASSERT_EQ(asked.size(), 15u);
  EXPECT_EQ(asked[0], (std::vector<double>{1.0, 1.0, 0.0}));
  const auto [lo, hi] = refine_bounds(2);
  for (const auto& p : asked)
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_GE(p[i], lo[i]);
      EXPECT_LE(p[i], hi[i]);
    }
  // The start is 0.06 below the top (0.25); the best found must be within 0.015 of it, truly.
  EXPECT_GT(-bowl(r.best).efficiency, 0.235) << r.best[0] << " " << r.best[1] << " " << r.best[2];
}

TEST(GaitRefiner, BayesianSearchNeverTakesAnInvalidTrialAndRepeatsItself) {
  auto with_hole = [](const std::vector<double>& p) {
    RefineStep s = bowl(p);
    if (p[0] > 1.1) s = {false, -99.0, 0.0};
    return s;
  };
  const RefineStep known{true, bowl({1.0, 1.0, 0.0}).efficiency, 0.0};
  auto search = [&](std::vector<std::vector<double>>& asked) {
    return refine_gait_bayes(
        two_variable_gait(), 10,
        [&](const std::vector<double>& p) {
          asked.push_back(p);
          return with_hole(p);
        },
        &known);
  };
  std::vector<std::vector<double>> first, second;
  const RefineResult a = search(first), b = search(second);
  EXPECT_EQ(first.size(), 10u);  // the known start costs no trial
  EXPECT_NE(first.front(), (std::vector<double>{1.0, 1.0, 0.0}));
  EXPECT_GT(a.best_efficiency, -1.0);
  EXPECT_LE(a.best[0], 1.1);
  EXPECT_EQ(first, second);
  EXPECT_EQ(a.best, b.best);
}

TEST(GaitRefiner, TheSubspaceScalesAndShiftsTheGait) {
  const optimizer::GaitFile f = two_variable_gait();
  const optimizer::GaitFile same = gait_at(f, open_loop_point(f));
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(same.gait[i][k], f.gait[i][k], 1e-12);
  // Scale 0.5 on the first variable; the second a quarter cycle later: cos(2 pi (t - 0.5)).
  const optimizer::GaitFile g = gait_at(f, {0.5, 1.0, 0.25});
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR(g.gait[0][k], 0.5 * f.gait[0][k], 1e-12);
    EXPECT_NEAR(g.gait[1][k], std::cos(2 * M_PI * (k / 10.0 - 0.5)), 2e-3);
  }
  EXPECT_THROW(gait_at(f, {1.0, 1.0}), std::invalid_argument);
}

// A harmonic's coefficients bend the waveform by that harmonic of its own fundamental: in phase
// with it (c) and a quarter of the harmonic's period off (s), scaled and shifted with it.
TEST(GaitRefiner, AHarmonicCoefficientAddsThatHarmonicLockedToTheFundamental) {
  const optimizer::GaitFile f = two_variable_gait();  // cos(2 pi t), cos(2 pi t - pi / 2)
  const std::vector<int> third = {3};
  EXPECT_EQ(open_loop_point(f, third), (std::vector<double>{1, 1, 0, 0, 0, 0, 0}));
  const auto [lo, hi] = refine_bounds(2, third);
  EXPECT_EQ(lo, (std::vector<double>{0.5, 0.5, -0.15, -0.15, -0.15, -0.15, -0.15}));
  EXPECT_EQ(hi, (std::vector<double>{1.5, 1.5, 0.15, 0.15, 0.15, 0.15, 0.15}));
  const optimizer::GaitFile same = gait_at(f, open_loop_point(f, third), third);
  const optimizer::GaitFile g = gait_at(f, {0.5, 1.0, 0.0, 0.1, 0.0, 0.0, 0.05}, third);
  const optimizer::GaitFile shifted = gait_at(f, {1.0, 1.0, 0.1, 0.0, 0.0, 0.0, 0.05}, third);
  const optimizer::GaitFile fifth = gait_at(f, {1, 1, 0, 0, 0, 0, 0, 0.1, 0, 0, 0}, {3, 5});
  for (int k = 0; k < 10; ++k) {
    const std::size_t j = static_cast<std::size_t>(k);
    const double w = 2 * M_PI * k / 10.0, w1 = w - M_PI / 2, w1s = w - 0.2 * M_PI - M_PI / 2;
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(same.gait[i][j], f.gait[i][j], 1e-12);
    EXPECT_NEAR(g.gait[0][j], 0.5 * (std::cos(w) + 0.1 * std::cos(3 * w)), 1e-12);
    EXPECT_NEAR(g.gait[1][j], std::cos(w1) + 0.05 * std::sin(3 * w1), 1e-12);
    EXPECT_NEAR(shifted.gait[1][j], std::cos(w1s) + 0.05 * std::sin(3 * w1s), 2e-3);
    EXPECT_NEAR(fifth.gait[0][j], std::cos(w) + 0.1 * std::cos(5 * w), 1e-12);
    EXPECT_NEAR(fifth.gait[1][j], f.gait[1][j], 1e-12);
  }
  EXPECT_THROW(gait_at(f, {1.0, 1.0, 0.0}, third), std::invalid_argument);
}

// Variable i's complex Fourier coefficient of harmonic h (the waveform's, whatever made it).
std::complex<double> harmonic_of(const optimizer::GaitFile& g, std::size_t i, int h) {
  const std::vector<double>& w = g.gait[i];
  const Eigen::Map<const Eigen::VectorXd> u(w.data(), static_cast<Eigen::Index>(w.size()));
  return setpoint_harmonics(u, h)(h - 1, 0);
}

// A swimmer whose best waveforms carry a third harmonic (set on the waveform, by its Fourier
// coefficients, not on the subspace): with the harmonic's numbers the searches get to it; with
// scales and phases alone no point has any third harmonic and they stay below its top.
TEST(GaitRefiner, WithTheThirdHarmonicTheSearchesReachAWaveformThatNeedsIt) {
  const optimizer::GaitFile f = two_variable_gait();
  const std::complex<double> want[2] = {std::polar(0.08, 0.4), std::polar(0.06, -1.2)};
  auto swimmer = [&](const std::vector<int>& harmonics) {
    return [&f, &want, harmonics](const std::vector<double>& p) {
      const optimizer::GaitFile g = gait_at(f, p, harmonics);
      double d = 0.0;
      for (std::size_t i = 0; i < 2; ++i)
        d += 0.2 * std::norm(harmonic_of(g, i, 1) - harmonic_of(f, i, 1)) +
             20.0 * std::norm(harmonic_of(g, i, 3) - want[i]);
      return RefineStep{true, 0.3 - d, 0.0, 0.1};
    };
  };
  const double top = 0.3, start = swimmer({})(open_loop_point(f)).efficiency;
  const RefineResult without = refine_gait(f, 40, swimmer({}));
  EXPECT_LT(without.best_efficiency, start + 0.005);  // (what resampling a shift adds)
  const RefineResult a = refine_gait(f, 60, swimmer({3}), nullptr, {3});
  EXPECT_GT(a.best_efficiency, top - 0.2 * (top - start)) << start;
  const optimizer::GaitFile best = gait_at(f, a.best, {3});
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_LT(std::abs(harmonic_of(best, i, 3) - want[i]), 0.03) << i;
  EXPECT_GT(refine_gait_bayes(f, 30, swimmer({3}), nullptr, {3}).best_efficiency, start + 0.02);
  EXPECT_GT(refine_gait_constrained(f, 30, swimmer({3}), 0.0, nullptr, {3}).best_efficiency,
            start + 0.02);
}

// Three variables sin(2 pi t), as a robot of three actuators.
optimizer::GaitFile three_variable_gait() {
  optimizer::GaitFile f = two_variable_gait();
  f.modes.push_back(optimizer::ShapeMode::spline({1, 0, 1, 0}));
  f.gait.assign(3, std::vector<double>(10));
  for (auto& row : f.gait)
    for (int k = 0; k < 10; ++k) row[static_cast<std::size_t>(k)] = std::sin(2 * M_PI * k / 10.0);
  return f;
}

TEST(GaitRefiner, EveryLaterVariableHasItsOwnPhase) {
  // A robot of three actuators tunes each later one's phase: 2m - 1 numbers.
  const optimizer::GaitFile f = three_variable_gait();
  EXPECT_EQ(open_loop_point(f), (std::vector<double>{1, 1, 1, 0, 0}));
  const auto [lo, hi] = refine_bounds(3);
  EXPECT_EQ(lo, (std::vector<double>{0.5, 0.5, 0.5, -0.15, -0.15}));
  EXPECT_EQ(hi, (std::vector<double>{1.5, 1.5, 1.5, 0.15, 0.15}));
  const optimizer::GaitFile g = gait_at(f, {1.0, 2.0, 1.0, 0.1, -0.2});
  for (int k = 0; k < 10; ++k) {
    const double t = k / 10.0;
    EXPECT_NEAR(g.gait[0][static_cast<std::size_t>(k)], std::sin(2 * M_PI * t), 1e-12);
    EXPECT_NEAR(g.gait[1][static_cast<std::size_t>(k)], 2 * std::sin(2 * M_PI * (t - 0.1)), 2e-2);
    EXPECT_NEAR(g.gait[2][static_cast<std::size_t>(k)], std::sin(2 * M_PI * (t + 0.2)), 1e-2);
  }
}

// Both searches over five numbers (three scales, two phases): a bowl with its top inside the
// bounds, every point asked for of the subspace's size and within its bounds.
TEST(GaitRefiner, BothSearchesClimbInTheSubspaceOfThreeVariables) {
  const std::vector<double> top = {1.1, 0.9, 1.2, 0.05, -0.04};
  const auto [lo, hi] = refine_bounds(3);
  auto bowl5 = [&](const std::vector<double>& p) {
    EXPECT_EQ(p.size(), 5u);
    double d = 0.0;
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_GE(p[i], lo[i] - 1e-12);
      EXPECT_LE(p[i], hi[i] + 1e-12);
      d += (i < 3 ? 1.0 : 4.0) * std::pow(p[i] - top[i], 2);
    }
    return RefineStep{true, 0.25 - d};
  };
  const double start = bowl5(open_loop_point(three_variable_gait())).efficiency;
  const RefineResult a = refine_gait(three_variable_gait(), 60, bowl5);
  EXPECT_GT(a.best_efficiency, start);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(a.best[i], top[i], i < 3 ? 0.05 : 0.03) << i;
  const RefineResult b = refine_gait_bayes(three_variable_gait(), 20, bowl5);
  EXPECT_GT(b.best_efficiency, start);
}

// The energy objective's shape: a smaller first amplitude always costs less per metre, but
// swims less, so the best command swims just the floor. Efficiency (towards -x)
// -(0.4 - 0.1 p0 - 0.5 (p1 - 0.9)^2 - (p2 - 0.05)^2), displacement -0.02 p0, floor 0.018: by
// hand the constrained top is p = (0.9, 0.9, 0.05), efficiency -0.31. The floored score of
// refine_gait has its top on the same point, as a kink.
RefineStep energy_like(const std::vector<double>& p) {
  RefineStep s;
  s.valid = true;
  s.efficiency = -(0.4 - 0.1 * p[0] - 0.5 * std::pow(p[1] - 0.9, 2) - std::pow(p[2] - 0.05, 2));
  s.displacement = -0.02 * p[0];
  return s;
}

TEST(GaitRefiner, TheConstrainedSearchWalksAlongTheFloorToItsTop) {
  const double floor = 0.018;
  std::vector<std::vector<double>> asked;
  const auto [lo, hi] = refine_bounds(2);
  auto trial = [&](const std::vector<double>& p) {
    asked.push_back(p);
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_GE(p[i], lo[i] - 1e-12);
      EXPECT_LE(p[i], hi[i] + 1e-12);
    }
    return energy_like(p);
  };
  const RefineStep known = energy_like({1.0, 1.0, 0.0});
  const RefineResult r = refine_gait_constrained(two_variable_gait(), 20, trial, floor, &known);
  EXPECT_LE(r.trials, 20);
  EXPECT_EQ(static_cast<int>(asked.size()), r.trials);  // the known start cost no trial
  ASSERT_FALSE(asked.empty());
  EXPECT_NE(asked[0], (std::vector<double>{1.0, 1.0, 0.0}));
  // The best swam the floor, and is near the hand-derived top.
  EXPECT_GE(std::abs(energy_like(r.best).displacement), floor * (1 - 1e-9));
  EXPECT_NEAR(r.best[0], 0.9, 0.02);
  EXPECT_NEAR(r.best[1], 0.9, 0.05);
  EXPECT_NEAR(r.best[2], 0.05, 0.03);
  EXPECT_LT(r.best_efficiency, -0.305);
  // Repeatable (resume), and a trial that did not swim the floor is never the best.
  std::vector<std::vector<double>> again;
  const RefineResult r2 = refine_gait_constrained(
      two_variable_gait(), 20,
      [&](const std::vector<double>& p) {
        again.push_back(p);
        return energy_like(p);
      },
      floor, &known);
  EXPECT_EQ(asked, again);
  EXPECT_EQ(r.best, r2.best);
}

TEST(GaitRefiner, TheConstrainedSearchNeverTakesAnInvalidTrial) {
  auto with_hole = [](const std::vector<double>& p) {
    RefineStep s = energy_like(p);
    if (p[0] < 0.95) s.valid = false;  // an aborted trial: its numbers must not be used
    s.efficiency = s.valid ? s.efficiency : -99.0;
    return s;
  };
  const RefineResult r = refine_gait_constrained(two_variable_gait(), 20, with_hole, 0.018);
  EXPECT_GE(r.best[0], 0.95);
  EXPECT_GT(r.best_efficiency, -1.0);
}

}  // namespace
}  // namespace swimbench::bench
