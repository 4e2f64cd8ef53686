#include "swimbench/bench/trial/gait_refiner.hpp"

#include "nlopt_trials.hpp"
#include "swimbench/bench/trial/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <exception>
#include <nlopt.hpp>
#include <stdexcept>

namespace swimbench::bench {

namespace {

// m scales and m - 1 shifts (none for a single variable), then two numbers per variable for
// each harmonic asked for.
std::size_t subspace_size(std::size_t m, const std::vector<int>& harmonics) {
  return (m > 1 ? 2 * m - 1 : m) + 2 * m * harmonics.size();
}

// A waveform's fundamental, A exp(i phi) of A cos(2 pi t + phi).
std::complex<double> fundamental(const std::vector<double>& w) {
  const Eigen::Map<const Eigen::VectorXd> u(w.data(), static_cast<Eigen::Index>(w.size()));
  return setpoint_harmonics(u, 1)(0, 0);
}

// The harmonics' part of variable i at time t of the start's cycle (shifted with it), locked to the
// variable's fundamental (amplitude, phase): a coefficient means the same bend of the waveform
// whatever the actuator's phase, and scales with its amplitude.
double harmonic_part(const std::vector<double>& p, std::size_t m, std::size_t i,
                     const std::vector<int>& harmonics, std::complex<double> fund, double t) {
  double h = 0.0;
  for (std::size_t j = 0; j < harmonics.size(); ++j) {
    const double a = harmonics[j] * (2 * M_PI * t + std::arg(fund));
    const std::size_t at = subspace_size(m, {}) + 2 * (j * m + i);
    h += std::abs(fund) * (p[at] * std::cos(a) + p[at + 1] * std::sin(a));
  }
  return h;
}

}  // namespace

std::vector<double> open_loop_point(const optimizer::GaitFile& start,
                                    const std::vector<int>& harmonics) {
  const std::size_t m = start.gait.size();
  std::vector<double> p(m, 1.0);
  p.resize(subspace_size(m, harmonics), 0.0);
  return p;
}

optimizer::GaitFile gait_at(const optimizer::GaitFile& start, const std::vector<double>& p,
                            const std::vector<int>& harmonics) {
  const std::size_t m = start.gait.size();
  if (p.size() != subspace_size(m, harmonics))
    throw std::invalid_argument("subspace point of the wrong size");
  optimizer::GaitFile f = start;
  const optimizer::Gait g = start.make_gait();
  std::vector<double> b(m), bd(m);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t n = start.gait[i].size();
    const auto fund = fundamental(start.gait[i]);
    for (std::size_t k = 0; k < n; ++k) {
      double t = static_cast<double>(k) / static_cast<double>(n) - (i > 0 ? p[m + i - 1] : 0.0);
      t -= std::floor(t);
      g.sample(t, b.data(), bd.data());
      f.gait[i][k] = p[i] * (b[i] + harmonic_part(p, m, i, harmonics, fund, t));
    }
  }
  return f;
}

std::pair<std::vector<double>, std::vector<double>> refine_bounds(
    std::size_t m, const std::vector<int>& harmonics) {
  const std::size_t n = subspace_size(m, harmonics);
  std::vector<double> lo(n, 0.5), hi(n, 1.5);
  // Phases up to 0.15 cycle either way; harmonic coefficients up to 0.15 of the fundamental.
  for (std::size_t i = m; i < n; ++i) lo[i] = -0.15, hi[i] = 0.15;
  return {lo, hi};
}

RefineResult refine_gait(const optimizer::GaitFile& start, int budget,
                         const std::function<RefineStep(const std::vector<double>&)>& trial,
                         const RefineStep* known_start, const std::vector<int>& harmonics) {
  const std::vector<double> x0 = open_loop_point(start, harmonics);
  const unsigned n = static_cast<unsigned>(x0.size());
  RefineResult out;
  out.best = x0;
  double worst = 0.0, sign = 0.0;
  bool have_best = false;
  bool first = true;
  std::exception_ptr failure;
  auto objective = [&](const std::vector<double>& x) {
    RefineStep s;
    if (first && known_start) {
      s = *known_start;
    } else {
      s = detail::trial_in_search(trial, x, failure);
      ++out.trials;
    }
    first = false;
    if (!s.valid) return worst;
    if (sign == 0.0) sign = s.efficiency < 0 ? -1.0 : 1.0;
    const double value = sign * s.efficiency;
    worst = have_best ? std::min(worst, value) : value;
    if (!have_best || value > sign * out.best_efficiency) {
      have_best = true;
      out.best = x;
      out.best_efficiency = s.efficiency;
    }
    return value;
  };
  struct Data {
    std::function<double(const std::vector<double>&)> f;
    unsigned n;
  } data{objective, n};
  nlopt::opt opt(nlopt::LN_BOBYQA, n);
  const auto [lo, hi] = refine_bounds(start.gait.size(), harmonics);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  std::vector<double> step(n, 0.15);
  for (std::size_t i = start.gait.size(); i < n; ++i) step[i] = 0.04;
  opt.set_initial_step(step);
  opt.set_maxeval(budget + (known_start ? 1 : 0));
  opt.set_xtol_abs(1e-3);
  opt.set_max_objective(
      [](unsigned, const double* x, double*, void* d) {
        const auto* self = static_cast<Data*>(d);
        return self->f(std::vector<double>(x, x + self->n));
      },
      &data);
  detail::run_search(opt, x0, failure);
  return out;
}

}  // namespace swimbench::bench
