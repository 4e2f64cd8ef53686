#include "swimbench/bench/trial/response_planner.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "nlopt_search.hpp"
#include "swimbench/optimizer/measured_cost.hpp"

namespace swimbench::bench {
namespace {

using cd = std::complex<double>;
// The trial's measured field has 20 phase bins; the planner's model field the same. Fewer
// segments and time samples than a trial's cost: the same number to 0.5 %, three times faster.
constexpr int kBins = 20, kSegments = 40, kTimeSamples = 40;

// Coefficients (Re, Im of harmonic h of actuator i, identified harmonics only) <-> setpoints.
struct Coefficients {
  std::vector<int> harmonics;  // the identified ones
  int actuators = 0, samples = 0;
  double limit = 1.0;

  Eigen::MatrixXd setpoints(const std::vector<double>& x) const {
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(samples, actuators);
    for (std::size_t q = 0; q < harmonics.size(); ++q)
      for (int i = 0; i < actuators; ++i) {
        const cd c(x[2 * (q * actuators + i)], x[2 * (q * actuators + i) + 1]);
        for (int k = 0; k < samples; ++k)
          u(k, i) += (c * std::polar(1.0, 2 * M_PI * harmonics[q] * k / samples)).real();
      }
    return u.cwiseMax(-limit).cwiseMin(limit);  // as the client's envelope clips them
  }

  std::vector<double> of(const Eigen::MatrixXd& u) const {
    const int top = *std::max_element(harmonics.begin(), harmonics.end());
    const Eigen::MatrixXcd h = setpoint_harmonics(u, top);
    std::vector<double> x;
    for (int q : harmonics)
      for (int i = 0; i < actuators; ++i) {
        x.push_back(std::clamp(h(q - 1, i).real(), -limit, limit));
        x.push_back(std::clamp(h(q - 1, i).imag(), -limit, limit));
      }
    return x;
  }
};

struct Search {
  const ResponseModel& model;
  const Coefficients& coef;
  double sign;
  int evaluations = 0;
  double best = -HUGE_VAL;
  std::vector<double> best_x;

  double score(const std::vector<double>& x) {
    ++evaluations;
    const ResponsePrediction p = predict(model, coef.setpoints(x));
    const double v =
        std::isfinite(p.efficiency)
            ? sign * floored_efficiency(p.efficiency, p.displacement, model.min_displacement)
            : -HUGE_VAL;
    if (v > best) best = v, best_x = x;
    return std::isfinite(v) ? v : -1e30;
  }
};

// The modelled work of each actuator for setpoints u (samples x actuators) whose harmonics are uh.
Eigen::VectorXd work_of(const ResponseModel& model, const Eigen::MatrixXd& u,
                        const Eigen::MatrixXcd& uh) {
  const FrequencyResponse& r = model.response;
  const int n = static_cast<int>(u.rows()), m = static_cast<int>(u.cols());
  // The actuators' states lag their setpoints by the fitted dead time and time constant.
  Eigen::MatrixXcd xh = uh;
  const double w = 2 * M_PI / r.period_s;
  for (int h = 1; h <= r.harmonics(); ++h)
    for (int i = 0; i < m; ++i)
      xh(h - 1, i) *= std::polar(1.0, -h * w * r.dead_time_s[static_cast<std::size_t>(i)]) /
                      cd(1.0, h * w * r.time_constant_s[static_cast<std::size_t>(i)]);
  const Eigen::MatrixXd rate = r.curvature_rate_at(uh, n);  // n x points
  const int p = r.points();
  Eigen::VectorXd ds = Eigen::VectorXd::Constant(p, 1.0 / (p - 1));
  ds(0) *= 0.5, ds(p - 1) *= 0.5;
  Eigen::VectorXd work = Eigen::VectorXd::Zero(m);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < m; ++i) {
      double state = 0.0;
      for (int h = 1; h <= r.harmonics(); ++h)
        state += (xh(h - 1, i) * std::polar(1.0, 2 * M_PI * h * k / n)).real();
      const double bending = (model.footprints.col(i).cwiseProduct(ds)).dot(rate.row(k));
      work(i) += std::max(0.0, state * bending) * r.period_s / n;
    }
  return work;
}

// Joules per cycle: each actuator's own scale where the model has one for every actuator.
double joules_of(const ResponseModel& model, const Eigen::VectorXd& work) {
  if (static_cast<Eigen::Index>(model.actuator_joules_per_work.size()) != work.size())
    return model.joules_per_work * work.sum();
  return Eigen::Map<const Eigen::VectorXd>(model.actuator_joules_per_work.data(), work.size())
      .dot(work);
}

}  // namespace

double modelled_work(const ResponseModel& model, const Eigen::MatrixXd& u) {
  return work_of(model, u, setpoint_harmonics(u, model.response.harmonics())).sum();
}

std::vector<double> modelled_actuator_work(const ResponseModel& model, const Eigen::MatrixXd& u) {
  const Eigen::VectorXd w = work_of(model, u, setpoint_harmonics(u, model.response.harmonics()));
  return {w.data(), w.data() + w.size()};
}

double fit_scale(const std::vector<std::pair<double, double>>& pairs) {
  double num = 0.0, den = 0.0;
  for (const auto& [modelled, measured] : pairs)
    if (std::isfinite(modelled) && std::isfinite(measured))
      num += modelled * measured, den += modelled * modelled;
  return den > 0 && num > 0 ? num / den : 1.0;
}

double relative_fit_residual(const std::vector<std::pair<double, double>>& pairs, double scale) {
  double miss = 0.0, total = 0.0;
  for (const auto& [modelled, measured] : pairs)
    if (std::isfinite(modelled) && std::isfinite(measured))
      miss += std::pow(measured - scale * modelled, 2), total += measured * measured;
  return total > 0 ? std::sqrt(miss / total) : 0.0;
}

double modelled_displacement(const ResponseModel& model, const Eigen::MatrixXd& u) {
  const Eigen::MatrixXcd uh = setpoint_harmonics(u, model.response.harmonics());
  return optimizer::measured_displacement(model.response.field(uh, kBins), model.fluid, kSegments)
      .x();
}

ResponsePrediction predict(const ResponseModel& model, const Eigen::MatrixXd& u) {
  const Eigen::MatrixXcd uh = setpoint_harmonics(u, model.response.harmonics());
  const Eigen::MatrixXd field = model.response.field(uh, kBins);
  ResponsePrediction p;
  p.displacement = model.displacement_scale *
                   optimizer::measured_displacement(field, model.fluid, kSegments).x();
  p.cost = model.objective == Objective::Energy
               ? joules_of(model, work_of(model, u, uh))
               : optimizer::measured_cost(field, model.fluid, kSegments, kTimeSamples);
  p.efficiency = p.cost > 0 ? p.displacement / p.cost : std::nan("");
  return p;
}

ResponsePlan plan_on_response(const ResponseModel& model,
                              const std::vector<Eigen::MatrixXd>& starts, double sign,
                              const ResponsePlanOptions& o) {
  Coefficients coef;
  for (int h = 1; h <= model.response.harmonics(); ++h)
    if (model.response.identified[static_cast<std::size_t>(h - 1)]) coef.harmonics.push_back(h);
  coef.actuators = model.response.actuators();
  coef.samples = o.samples;
  coef.limit = o.limit;
  Search search{model, coef, sign, 0, -HUGE_VAL, {}};
  for (const auto& start : starts) {
    std::vector<double> x = coef.of(start);
    search.score(x);
    const unsigned n = static_cast<unsigned>(x.size());
    nlopt::opt opt(nlopt::LN_BOBYQA, n);
    opt.set_lower_bounds(std::vector<double>(n, -o.limit));
    opt.set_upper_bounds(std::vector<double>(n, o.limit));
    opt.set_initial_step(std::vector<double>(n, 0.1));
    opt.set_maxeval(o.evaluations_per_start);
    opt.set_xtol_abs(1e-4);
    detail::nlopt_search(opt, x, search, true);
  }
  ResponsePlan plan;
  if (search.best_x.empty()) return plan;
  plan.setpoints = coef.setpoints(search.best_x);
  plan.predicted = predict(model, plan.setpoints);
  plan.evaluations = search.evaluations;
  return plan;
}

}  // namespace swimbench::bench
