#include "swimbench/bench/trial/body_response_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "nlopt_search.hpp"

namespace swimbench::bench {
namespace {

using cd = std::complex<double>;
constexpr int kFitLinks = 32;  // the fit's beam: the response to 1 % of a finer one's, 4x faster

// Piecewise-linear interpolation of evenly spaced samples v (tail to head) at s in [0, 1].
template <typename V>
auto sample_at(const V& v, double s) {
  const double u = std::clamp(s, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(u), v.size() - 2);
  const double f = u - static_cast<double>(i);
  return (1 - f) * v(i) + f * v(i + 1);
}

// b at s: log-linear between the tail, middle and head values.
double stiffness_at(const BodyResponseParameters& p, double s) {
  const auto& k = p.stiffness;
  const double f = s < 0.5 ? 2 * s : 2 * s - 1;
  const double a = std::log(s < 0.5 ? k[0] : k[1]), b = std::log(s < 0.5 ? k[1] : k[2]);
  return std::exp((1 - f) * a + f * b);
}

// The beam's curvature at `points` evenly spaced points for every column of kappa0 (evenly
// spaced samples, as fine as the actuators' profiles need, x actuators).
Eigen::MatrixXcd bend(const BodyResponseParameters& p, double omega, const Eigen::MatrixXd& kappa0,
                      int points, int links) {
  // Nodes on every sample point: the curvature is read where kappa0 was given, not interpolated.
  const int n = points > 1 ? (links + points - 2) / (points - 1) * (points - 1) : links;
  const double h = 1.0 / n;
  // Joint k (node k + 1) bends with the second difference of the deflection at its nodes.
  Eigen::MatrixXcd d = Eigen::MatrixXcd::Zero(n - 1, n + 1);
  Eigen::VectorXcd c(n - 1);
  Eigen::MatrixXcd driven(n - 1, kappa0.cols());
  for (int k = 0; k < n - 1; ++k) {
    d(k, k) = d(k, k + 2) = 1.0 / (h * h);
    d(k, k + 1) = -2.0 / (h * h);
    const double s = (k + 1) * h, b = stiffness_at(p, s);
    c(k) = b * cd(1.0, omega * p.damping_time);
    for (Eigen::Index j = 0; j < kappa0.cols(); ++j) driven(k, j) = b * sample_at(kappa0.col(j), s);
  }
  const cd z(-omega * omega * p.inertia_time, omega);  // the water's resistance over xi
  Eigen::MatrixXcd a = h * d.transpose() * c.asDiagonal() * d;
  for (int j = 0; j <= n; ++j) a(j, j) += z * ((j == 0 || j == n) ? 0.5 * h : h);
  const Eigen::MatrixXcd y = a.partialPivLu().solve(h * d.transpose() * driven);
  const Eigen::MatrixXcd joints = d * y;
  Eigen::MatrixXcd out(points, kappa0.cols());
  const cd free_end = 1.0 / cd(1.0, omega * p.damping_time);  // no moment at a free end
  for (Eigen::Index j = 0; j < kappa0.cols(); ++j) {
    Eigen::VectorXcd nodes(n + 1);
    nodes(0) = free_end * kappa0(0, j);
    nodes(n) = free_end * kappa0(kappa0.rows() - 1, j);
    nodes.segment(1, n - 1) = joints.col(j);
    for (int q = 0; q < points; ++q)
      out(q, j) = sample_at(nodes, static_cast<double>(q) / (points - 1));
  }
  return out;
}

cd actuator_lag(const BodyResponseParameters& p, double omega) {
  return std::polar(1.0, -omega * p.dead_time) / cd(1.0, omega * p.time_constant);
}

double harmonic_weight(int h) {
  return 1.0 / (h * h);
}

// The tracker cannot see the curvature of a free end: it extrapolates the last tenth of the body
// at each end (a robot whose actuators stop short of its ends measures curvature there that the
// beam, rightly, says is none). The fit compares the rest.
constexpr double kEndMargin = 0.1;
Eigen::MatrixXcd interior(const Eigen::MatrixXcd& g) {
  const Eigen::Index p = g.rows();
  const auto skip =
      static_cast<Eigen::Index>(std::ceil(kEndMargin * static_cast<double>(p - 1) - 1e-9));
  return p > 2 * skip + 2 ? g.middleRows(skip, p - 2 * skip).eval() : g;
}

// The residual of parameters p against the identified response; fills p.gains (least squares,
// none negative).
double misfit(BodyResponseParameters& p, const FrequencyResponse& r, const Eigen::MatrixXd& f) {
  const int m = static_cast<int>(f.cols());
  const double w = 2 * M_PI / r.period_s;
  std::vector<Eigen::MatrixXcd> model(static_cast<std::size_t>(r.harmonics())), seen(model);
  std::vector<double> num(static_cast<std::size_t>(m), 0.0), den(num);
  double total = 0.0;
  for (int h = 1; h <= r.harmonics(); ++h) {
    if (!r.identified[static_cast<std::size_t>(h - 1)]) continue;
    auto& mh = model[static_cast<std::size_t>(h - 1)];
    auto& g = seen[static_cast<std::size_t>(h - 1)];
    mh = interior(actuator_lag(p, h * w) * bend(p, h * w, f, r.points(), kFitLinks));
    g = interior(r.gain[h - 1]);
    for (int i = 0; i < m; ++i) {
      num[static_cast<std::size_t>(i)] += harmonic_weight(h) * mh.col(i).dot(g.col(i)).real();
      den[static_cast<std::size_t>(i)] += harmonic_weight(h) * mh.col(i).squaredNorm();
    }
    total += harmonic_weight(h) * g.squaredNorm();
  }
  p.gains.assign(static_cast<std::size_t>(m), 0.0);
  for (int i = 0; i < m; ++i)
    if (den[static_cast<std::size_t>(i)] > 0)
      p.gains[static_cast<std::size_t>(i)] =
          std::max(0.0, num[static_cast<std::size_t>(i)] / den[static_cast<std::size_t>(i)]);
  double miss = 0.0;
  for (int h = 1; h <= r.harmonics(); ++h) {
    if (!r.identified[static_cast<std::size_t>(h - 1)]) continue;
    const auto& mh = model[static_cast<std::size_t>(h - 1)];
    const auto& g = seen[static_cast<std::size_t>(h - 1)];
    for (int i = 0; i < m; ++i)
      miss += harmonic_weight(h) *
              (g.col(i) - p.gains[static_cast<std::size_t>(i)] * mh.col(i)).squaredNorm();
  }
  return total > 0 ? std::sqrt(miss / total) : 1.0;
}

BodyResponseParameters from_vector(const std::vector<double>& x) {
  BodyResponseParameters p;
  p.stiffness = {std::exp(x[0]), std::exp(x[1]), std::exp(x[2])};
  p.damping_time = x[3];
  p.inertia_time = x[4];
  p.dead_time = x[5];
  p.time_constant = x[6];
  return p;
}

std::vector<double> to_vector(const BodyResponseParameters& p) {
  return {std::log(p.stiffness[0]), std::log(p.stiffness[1]), std::log(p.stiffness[2]),
          p.damping_time,           p.inertia_time,           p.dead_time,
          p.time_constant};
}

struct FitSearch {
  const FrequencyResponse& r;
  const Eigen::MatrixXd& f;
  BodyResponseFit best;
  double score(const std::vector<double>& x) {
    ++best.evaluations;
    BodyResponseParameters p = from_vector(x);
    const double v = misfit(p, r, f);
    if (std::isfinite(v) && v < best.relative_residual) best.params = p, best.relative_residual = v;
    return std::isfinite(v) ? v : 1e30;
  }
};

void local_fit(FitSearch& s, std::vector<double> x, int evaluations) {
  const std::vector<double> lo{std::log(1e-5), std::log(1e-5), std::log(1e-5), 0, 0, 0, 0},
      hi{std::log(10.0), std::log(10.0), std::log(10.0), 0.2, 2.0, 0.1, 0.5};
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::clamp(x[k], lo[k], hi[k]);
  nlopt::opt o(nlopt::LN_BOBYQA, static_cast<unsigned>(x.size()));
  o.set_lower_bounds(lo);
  o.set_upper_bounds(hi);
  o.set_initial_step({0.5, 0.5, 0.5, 0.01, 0.05, 0.005, 0.02});
  o.set_maxeval(evaluations);
  o.set_xtol_rel(1e-4);
  detail::nlopt_search(o, x, s, false);
}

}  // namespace

double BodyResponseParameters::sperm_number(double omega) const {
  return std::pow(omega / stiffness[1], 0.25);
}

Eigen::VectorXcd body_curvature_response(const BodyResponseParameters& p, double omega,
                                         const Eigen::VectorXd& kappa0, int links) {
  return bend(p, omega, kappa0, static_cast<int>(kappa0.size()), links).col(0);
}

BodyResponseFit fit_body_response(const FrequencyResponse& identified,
                                  const Eigen::MatrixXd& footprints,
                                  const BodyResponseParameters* start) {
  if (footprints.rows() < 2 || footprints.cols() != identified.actuators())
    throw IdentificationError("the footprints do not match the identified response's size");
  FitSearch s{identified, footprints, {}};
  if (start) {
    local_fit(s, to_vector(*start), 300);
    return s.best;
  }
  const double w = 2 * M_PI / identified.period_s;
  for (double sp : {2.0, 4.0, 8.0, 12.0})
    for (double inertia : {0.001, 0.3}) {
      BodyResponseParameters p;
      const double b = w / std::pow(sp, 4);
      p.stiffness = {b, b, b};
      p.damping_time = 0.005;
      p.inertia_time = inertia;
      p.dead_time = 0.01;
      p.time_constant = 0.05;
      local_fit(s, to_vector(p), 400);
    }
  return s.best;
}

FrequencyResponse predicted_response(const BodyResponseParameters& p,
                                     const Eigen::MatrixXd& footprints, double gain,
                                     const FrequencyResponse& like) {
  FrequencyResponse r;
  r.period_s = like.period_s;
  r.identified = like.identified;
  r.bias = Eigen::VectorXd::Zero(like.points());
  const double w = 2 * M_PI / like.period_s;
  for (int h = 1; h <= like.harmonics(); ++h)
    r.gain.push_back(gain * actuator_lag(p, h * w) *
                     bend(p, h * w, footprints, like.points(), kFitLinks));
  r.dead_time_s.assign(static_cast<std::size_t>(footprints.cols()), p.dead_time);
  r.time_constant_s.assign(static_cast<std::size_t>(footprints.cols()), p.time_constant);
  return r;
}

}  // namespace swimbench::bench
