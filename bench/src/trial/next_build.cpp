#include "swimbench/bench/trial/next_build.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <numeric>
#include <string>

#include "nlopt_search.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/experiment_identification.hpp"
#include "swimbench/bench/trial/objective.hpp"

namespace swimbench::bench {
namespace {

using Footprints = std::vector<std::array<double, 2>>;
constexpr double kPlantMinFootprint = 0.1;  // what a plant file can build (plant_config.cpp)
constexpr double kMinSeparation = 0.25;     // along the body, for self-contact (as the optimiser)
constexpr int kBins = 20, kSamples = 200;
// The beam reads the actuators' profiles this finely (a flat top's ramps are 0.03 L long).
constexpr int kProfilePoints = 201;
constexpr double kLeastWeight = 0.01;  // of a gap or an extra length, in the search

// 2K + 1 weights (K + 1 gaps, then K lengths beyond the minimum) share what the minimum lengths
// leave of the body: every point of the search is a buildable layout.
Footprints footprints_of(const std::vector<double>& w, int k, double fmin) {
  const double sum = std::accumulate(w.begin(), w.end(), 0.0), free = 1.0 - k * fmin;
  Footprints f;
  double s = 0.0;
  for (int i = 0; i < k; ++i) {
    s += free * w[static_cast<std::size_t>(i)] / sum;
    const double len = fmin + free * w[static_cast<std::size_t>(k + 1 + i)] / sum;
    f.push_back({std::min(s, 1.0 - fmin), std::min(1.0, s + len)});
    s += len;
  }
  return f;
}

// Actuator i driven at phase -direction 2 pi centre_i / wavelength: a wave along the body.
Eigen::MatrixXd travelling_wave(const Footprints& f, double amplitude, double wavelength,
                                double direction) {
  Eigen::MatrixXd u(kSamples, static_cast<Eigen::Index>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double c = 0.5 * (f[i][0] + f[i][1]);
    for (int n = 0; n < kSamples; ++n)
      u(n, static_cast<Eigen::Index>(i)) =
          amplitude *
          std::cos(2 * M_PI * (static_cast<double>(n) / kSamples - direction * c / wavelength));
  }
  return u;
}

std::vector<Eigen::MatrixXd> wave_starts(const Footprints& f, double limit, bool all) {
  std::vector<Eigen::MatrixXd> s;
  for (double wavelength : all ? std::vector<double>{1.0, 0.6} : std::vector<double>{0.8})
    for (double direction : {1.0, -1.0})
      s.push_back(travelling_wave(f, 0.8 * limit, wavelength, direction));
  return s;
}

// The setpoints whose preferred curvature over these footprints (points x actuators) comes
// nearest to the seed's field, within the envelope: the paper's optimum as this layout can ask
// for it.
Eigen::MatrixXd seed_setpoints(const Eigen::MatrixXd& seed, const Eigen::MatrixXd& footprints,
                               double limit) {
  const Eigen::MatrixXd u = footprints.colPivHouseholderQr().solve(seed.transpose()).transpose();
  return u.cwiseMax(-limit).cwiseMin(limit);
}

// The layout search's starts: the best plan so far (same actuator count, so its setpoints drive
// the new layout too), or the seed and waves both ways before there is one.
std::vector<Eigen::MatrixXd> layout_starts(const Footprints& f, const ResponseModel& m,
                                           const Eigen::MatrixXd& seed, double limit,
                                           const Eigen::MatrixXd& best) {
  if (best.size()) return {best};
  std::vector<Eigen::MatrixXd> s = wave_starts(f, limit, false);
  if (seed.size()) s.push_back(seed_setpoints(seed, m.footprints, limit));
  return s;
}

struct Planned {
  ResponsePlan plan;
  bool contact = false;
  double score = -HUGE_VAL;  // signed, floored; -inf when it bends the body into itself
};

Planned plan_build(const ResponseModel& m, const std::vector<Eigen::MatrixXd>& starts, double sign,
                   int evaluations, const NextBuildRequest& q) {
  Planned p;
  ResponsePlanOptions o;
  o.limit = q.limit;
  o.samples = kSamples;
  o.evaluations_per_start = evaluations;
  p.plan = plan_on_response(m, starts, sign, o);
  if (p.plan.setpoints.size() == 0) return p;
  const Eigen::MatrixXcd uh = setpoint_harmonics(p.plan.setpoints, m.response.harmonics());
  p.contact = field_self_contact(m.response.field(uh, kBins), q.half_width);
  const ResponsePrediction& r = p.plan.predicted;
  if (!p.contact && std::isfinite(r.efficiency))
    p.score = sign * floored_efficiency(r.efficiency, r.displacement, m.min_displacement);
  return p;
}

double mean_gain(const BodyResponseParameters& p) {
  double s = 0.0;
  for (double g : p.gains) s += g / static_cast<double>(p.gains.size());
  return s;
}

struct LayoutSearch {
  const ResponseModel& identified;
  const Eigen::MatrixXd& seed;
  const BodyResponseFit& body;
  const NextBuildRequest& q;
  double sign, gain;
  Footprints best;
  Planned best_plan;
  int evaluations = 0;

  double score(const std::vector<double>& w) {
    const Footprints f = footprints_of(w, q.actuators, q.footprint_min);
    const ResponseModel m =
        model_of_build(identified, body.params, gain, f, q.amplitude, q.profile);
    const Planned p =
        plan_build(m, layout_starts(f, m, seed, q.limit, best_plan.plan.setpoints), sign, 80, q);
    evaluations += p.plan.evaluations;
    if (p.score > best_plan.score) best = f, best_plan = p;
    return std::isfinite(p.score) ? p.score : -1e30;
  }
};

// Footprints tiling the body evenly, then the local search over layouts from them.
Footprints search_layout(LayoutSearch& s) {
  const int k = s.q.actuators;
  const double free = 1.0 - k * s.q.footprint_min;
  std::vector<double> w(static_cast<std::size_t>(2 * k + 1), kLeastWeight);
  // Tiled: no gaps, every footprint 1 / K long.
  if (free > 1e-9)
    for (int i = 0; i < k; ++i)
      w[static_cast<std::size_t>(k + 1 + i)] = (1.0 / k - s.q.footprint_min) / free;
  for (auto& v : w) v = std::max(v, kLeastWeight);
  s.score(w);
  nlopt::opt o(nlopt::LN_BOBYQA, static_cast<unsigned>(w.size()));
  o.set_lower_bounds(std::vector<double>(w.size(), kLeastWeight));
  o.set_upper_bounds(std::vector<double>(w.size(), 1.0));
  o.set_initial_step(std::vector<double>(w.size(), 0.1));
  o.set_maxeval(20 + 6 * k);
  o.set_xtol_abs(1e-3);
  detail::nlopt_search(o, w, s, true);
  return s.best;
}

// The jackknife over the trials: the proposal's predicted efficiency with each trial left out.
double jackknife_spread(const NextBuildDesign& d, const NextBuildRequest& q,
                        const Eigen::MatrixXd& built, const LeaveOneOut& leave_one_out, int trials,
                        int& fits) {
  std::vector<double> e;
  for (int i = 0; i < trials; ++i) {
    const std::optional<ResponseModel> m = leave_one_out(i);
    if (!m) continue;
    const BodyResponseFit f = fit_body_response(m->response, built, &d.body.params);
    if (f.relative_residual > kPoorBodyFit) continue;
    ResponseModel b =
        model_of_build(*m, f.params, mean_gain(f.params), d.footprints, q.amplitude, q.profile);
    b.joules_per_work = d.joules_per_work;
    const ResponsePrediction p = predict(b, d.setpoints);
    if (std::isfinite(p.efficiency)) e.push_back(p.efficiency);
  }
  fits = static_cast<int>(e.size());
  if (e.size() < 2) return std::nan("");
  const double n = static_cast<double>(e.size());
  const double mean = std::accumulate(e.begin(), e.end(), 0.0) / n;
  double ss = 0.0;
  for (double v : e) ss += (v - mean) * (v - mean);
  return std::sqrt((n - 1) / n * ss);
}

}  // namespace

void check_next_build_request(const NextBuildRequest& q) {
  if (q.actuators < 1 || q.actuators > 16)
    throw NextBuildError("--actuators " + std::to_string(q.actuators) +
                         ": 1 to 16 (a controller's channels)");
  if (!(q.footprint_min >= kPlantMinFootprint) || q.footprint_min > 1.0)
    throw NextBuildError("--footprint-min " + std::to_string(q.footprint_min) +
                         ": at least 0.1 body lengths (the shortest footprint a plant file "
                         "builds) and at most 1");
  if (q.actuators * q.footprint_min > 1.0 + 1e-12)
    throw NextBuildError("--actuators " + std::to_string(q.actuators) + " x --footprint-min " +
                         std::to_string(q.footprint_min) + " = " +
                         std::to_string(q.actuators * q.footprint_min) +
                         " body lengths of footprint, longer than the body (1)");
}

ResponseModel model_of_build(const ResponseModel& identified, const BodyResponseParameters& body,
                             double gain, const Footprints& footprints, double amplitude,
                             FootprintProfile profile) {
  ResponseModel m = identified;
  m.actuator_joules_per_work.clear();  // the built robot's actuators', not the proposal's
  const optimizer::Design shapes = footprint_bumps(footprints, amplitude, profile);
  m.footprints = footprint_matrix(shapes, identified.response.points());
  m.response =
      predicted_response(body, footprint_matrix(shapes, kProfilePoints), gain, identified.response);
  return m;
}

bool field_self_contact(const Eigen::MatrixXd& field, double half_width) {
  const Eigen::Index p = field.cols();
  if (p < 2) return false;
  const double ds = 1.0 / static_cast<double>(p - 1), clearance = 2 * half_width;
  const int apart = static_cast<int>(std::ceil(kMinSeparation / ds));
  std::vector<double> x(static_cast<std::size_t>(p)), y(x.size());
  for (Eigen::Index k = 0; k < field.rows(); ++k) {
    double theta = 0.0;
    for (Eigen::Index j = 1; j < p; ++j) {
      const double mid = theta + 0.25 * (field(k, j - 1) + field(k, j)) * ds;
      theta += 0.5 * (field(k, j - 1) + field(k, j)) * ds;
      x[static_cast<std::size_t>(j)] = x[static_cast<std::size_t>(j - 1)] + ds * std::cos(mid);
      y[static_cast<std::size_t>(j)] = y[static_cast<std::size_t>(j - 1)] + ds * std::sin(mid);
    }
    for (Eigen::Index i = 0; i < p; ++i)
      for (Eigen::Index j = i + apart; j < p; ++j)
        if (std::hypot(x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(j)],
                       y[static_cast<std::size_t>(i)] - y[static_cast<std::size_t>(j)]) < clearance)
          return true;
  }
  return false;
}

namespace {

// The beam fitted to the built robot's response, and checked against its best trial: the built
// robot on the beam, with the energy scale refitted to the beam's response (the identified one's
// scale belongs to the identified response).
ResponseModel fit_body(const BuiltRobot& built, const Eigen::MatrixXd& profiles,
                       NextBuildDesign& d) {
  d.body = fit_body_response(built.identified.response, profiles);
  auto percent = [](double v) { return std::to_string(static_cast<int>(std::lround(100 * v))); };
  if (d.body.relative_residual > kPoorBodyFit)
    throw NextBuildError("the body model (an elastic beam in water) leaves " +
                         percent(d.body.relative_residual) +
                         " % of the identified response unexplained (at most " +
                         percent(kPoorBodyFit) + " %): not enough to design on");
  d.gain = mean_gain(d.body.params);
  ResponseModel m = built.identified;
  m.actuator_joules_per_work.clear();  // one scale, refitted to the beam's response below
  m.response = predicted_response(d.body.params, profiles, d.gain, built.identified.response);
  std::vector<std::pair<double, double>> work;
  for (const auto& [u, joules] : built.energies) work.emplace_back(modelled_work(m, u), joules);
  m.joules_per_work = d.joules_per_work = fit_scale(work);
  const ResponsePrediction p = predict(m, built.best_setpoints);
  d.best_trial_predicted = floored_efficiency(p.efficiency, p.displacement, m.min_displacement);
  const double miss = std::abs(d.best_trial_predicted / built.best_measured - 1.0);
  if (!(miss <= kPoorPrediction))
    throw NextBuildError("the body model predicts " + std::to_string(d.best_trial_predicted) +
                         " for the built robot's best trial, which measured " +
                         std::to_string(built.best_measured) + " (off by " + percent(miss) +
                         " %, at most " + percent(kPoorPrediction) +
                         " %): not enough to design on");
  return m;
}

// The built robot's own actuators planned on the same body model, from travelling waves.
void plan_built(const BuiltRobot& built, const ResponseModel& m, const NextBuildRequest& q,
                NextBuildDesign& d) {
  const int k = static_cast<int>(m.footprints.cols());
  Footprints even;
  for (int i = 0; i < k; ++i) even.push_back({static_cast<double>(i) / k, (i + 1.0) / k});
  std::vector<Eigen::MatrixXd> starts = wave_starts(even, q.limit, true);
  starts.push_back(built.best_setpoints);
  const Planned b = plan_build(m, starts, built.sign, 400, q);
  d.original = b.plan.predicted;
  d.original_setpoints = b.plan.setpoints;
  d.evaluations += b.plan.evaluations;
}

}  // namespace

NextBuildDesign design_next_build(const BuiltRobot& built, const NextBuildRequest& q) {
  check_next_build_request(q);
  NextBuildDesign d;
  const Eigen::MatrixXd profiles = footprint_matrix(built.shapes, kProfilePoints);
  const ResponseModel on_beam = fit_body(built, profiles, d);
  plan_built(built, on_beam, q, d);
  LayoutSearch s{on_beam, built.seed_field, d.body, q, built.sign, d.gain, {}, {}, 0};
  d.footprints = search_layout(s);
  if (d.footprints.empty())
    throw NextBuildError("no layout of " + std::to_string(q.actuators) +
                         " actuators swims without bending the body into itself");
  const ResponseModel chosen =
      model_of_build(on_beam, d.body.params, d.gain, d.footprints, q.amplitude, q.profile);
  std::vector<Eigen::MatrixXd> starts = wave_starts(d.footprints, q.limit, true);
  starts.push_back(s.best_plan.plan.setpoints);
  if (built.seed_field.size())
    starts.push_back(seed_setpoints(built.seed_field, chosen.footprints, q.limit));
  const Planned final_plan = plan_build(chosen, starts, built.sign, 400, q);
  const Planned& best = final_plan.score >= s.best_plan.score ? final_plan : s.best_plan;
  d.setpoints = best.plan.setpoints;
  d.predicted = best.plan.predicted;
  d.self_contact = best.contact;
  d.evaluations += s.evaluations + final_plan.plan.evaluations;
  d.efficiency_spread =
      jackknife_spread(d, q, profiles, built.leave_one_out, built.trials, d.jackknife_fits);
  return d;
}

}  // namespace swimbench::bench
