#include "swimbench/bench/trial/plant_grader.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <stdexcept>

#include "swimbench/bench/trial/command_planner.hpp"
#include "swimbench/bench/trial/simulated_trial.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kSamples = 400;   // setpoint samples over one cycle
constexpr double kLimit = 1.0;  // |setpoint| at most this: the envelope, as a trial sends it
constexpr const char* kVersion = "plant-grade/4";

// Fourier coefficients (a_ik, b_ik; harmonic k of actuator i) <-> setpoints over one cycle.
Eigen::MatrixXd synthesise(const std::vector<double>& x, int m, int harmonics) {
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(kSamples, m);
  for (int j = 0; j < kSamples; ++j) {
    const double t = static_cast<double>(j) / kSamples;
    for (int i = 0; i < m; ++i)
      for (int k = 1; k <= harmonics; ++k) {
        const std::size_t c = static_cast<std::size_t>(2 * (i * harmonics + k - 1));
        u(j, i) += x[c] * std::cos(2 * M_PI * k * t) + x[c + 1] * std::sin(2 * M_PI * k * t);
      }
  }
  // What the robot gets: the client's envelope clips what exceeds it, as it clips a trial's.
  return u.cwiseMax(-kLimit).cwiseMin(kLimit);
}

std::vector<double> project(const Eigen::MatrixXd& u, int harmonics) {
  const int n = static_cast<int>(u.rows()), m = static_cast<int>(u.cols());
  std::vector<double> x(static_cast<std::size_t>(2 * m * harmonics), 0.0);
  for (int i = 0; i < m; ++i)
    for (int k = 1; k <= harmonics; ++k)
      for (int j = 0; j < n; ++j) {
        const double t = static_cast<double>(j) / n;
        const std::size_t c = static_cast<std::size_t>(2 * (i * harmonics + k - 1));
        x[c] += 2.0 / n * u(j, i) * std::cos(2 * M_PI * k * t);
        x[c + 1] += 2.0 / n * u(j, i) * std::sin(2 * M_PI * k * t);
      }
  return x;
}

// FNV-1a: a stable hash across builds and machines (std::hash is neither).
std::string fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string cache_key(const GradeRequest& q) {
  json k = {
      {"version", kVersion},
      {"plant", q.plant_text},
      {"objective", describe(q.objective)},
      {"period", q.period_s},
      {"cycles", q.measure_cycles},
      {"settle", q.settle_cycles},
      {"fluid",
       {static_cast<int>(q.model_fluid.re), q.model_fluid.drag_ratio, q.model_fluid.slenderness}},
      {"sign", q.sign},
      {"floor", q.min_displacement},
      {"evaluations", q.evaluations_per_start},
      {"harmonics", q.harmonics},
      {"subspace", q.subspace_evaluations}};
  for (const auto& s : q.starts) k["starts"].push_back(project(s, 8));
  for (const auto& m : q.host_shapes)
    k["host"].push_back(
        {static_cast<int>(m.type()),
         m.type() == optimizer::ModeType::Spline ? m.control_points() : std::vector<double>{},
         m.wavenumber(), static_cast<int>(m.phase()), m.joint_position().value_or(0)});
  return fnv1a(k.dump());
}

// The search: every point a simulated trial on the plant's truth, scored by the objective in
// the direction of travel; an invalid trial is the worst score seen, never the best.
class GradeSearch {
 public:
  GradeSearch(const PlantSetup& plant, const GradeRequest& q) : plant_(plant), host_(plant), q_(q) {
    if (!q.host_shapes.empty()) host_.plant.actuator_shapes = q.host_shapes;
  }

  double score(const std::vector<double>& x, int harmonics) {
    return score(synthesise(x, static_cast<int>(plant_.plant.actuators.size()), harmonics));
  }

  // Setpoints over one cycle as they are (clipped to the envelope as a trial's are).
  double score(const Eigen::MatrixXd& setpoints) {
    ++evaluations_;
    const Eigen::MatrixXd u = setpoints.cwiseMax(-kLimit).cwiseMin(kLimit);
    const optimizer::GaitFile command = setpoint_gait(host_, u, 40, q_.model_fluid);
    const TrialSpec spec = trial_spec(command, q_.period_s, q_.measure_cycles, q_.settle_cycles);
    const TrialResult r = run_simulated_trial(plant_, spec, q_.model_fluid, {},
                                              SimulatedCamera::Truth, &host_.plant.actuator_shapes);
    const double e = q_.objective == Objective::Energy ? r.energy_efficiency : r.efficiency;
    if (!r.valid || !std::isfinite(e)) return worst_;
    const double v = q_.sign * floored_efficiency(e, r.displacement, q_.min_displacement);
    worst_ = have_ ? std::min(worst_, v) : v;
    if (!have_ || v > best_score_) {
      best_score_ = v;
      have_ = true;
      best_.command = command;
      best_.efficiency = e;
      best_setpoints_ = u;
    }
    return v;
  }

  // A local search from `start` over `harmonics` harmonics of every actuator's setpoint.
  void from(const Eigen::MatrixXd& start, int harmonics, int evaluations) {
    harmonics_ = harmonics;
    std::vector<double> x = project(start, harmonics);
    const unsigned n = static_cast<unsigned>(x.size());
    nlopt::opt opt(nlopt::LN_BOBYQA, n);
    opt.set_lower_bounds(std::vector<double>(n, -1.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    for (double& v : x) v = std::clamp(v, -1.0, 1.0);
    opt.set_initial_step(std::vector<double>(n, 0.12));
    opt.set_maxeval(evaluations);
    opt.set_xtol_abs(1e-3);
    opt.set_max_objective(
        [](unsigned k, const double* v, double*, void* self) {
          auto* me = static_cast<GradeSearch*>(self);
          return me->score(std::vector<double>(v, v + k), me->harmonics_);
        },
        this);
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      // Steps below what the trials resolve: the best so far stands.
    }
  }

  // A local search from `start` over each actuator's amplitude (x 0.5 to 1.5) and time shift
  // (+-0.15 cycle, the first actuator's fixed): the few directions in which a closed loop's
  // measured steps move, so that the grade has tried them too, harmonics and all.
  void around(const Eigen::MatrixXd& start, int evaluations) {
    const int m = static_cast<int>(start.cols()), n = 2 * m - 1;
    std::vector<double> x(static_cast<std::size_t>(n), 0.0), lo(x), hi(x), step(x);
    for (int i = 0; i < n; ++i) {
      const bool scale = i < m;
      x[static_cast<std::size_t>(i)] = scale ? 1.0 : 0.0;
      lo[static_cast<std::size_t>(i)] = scale ? 0.5 : -0.15;
      hi[static_cast<std::size_t>(i)] = scale ? 1.5 : 0.15;
      step[static_cast<std::size_t>(i)] = scale ? 0.1 : 0.03;
    }
    around_start_ = start;
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_initial_step(step);
    opt.set_maxeval(evaluations);
    opt.set_xtol_abs(1e-3);
    opt.set_max_objective(
        [](unsigned k, const double* v, double*, void* self) {
          auto* me = static_cast<GradeSearch*>(self);
          return me->score(me->scaled_and_shifted(std::vector<double>(v, v + k)));
        },
        this);
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      // Steps below what the trials resolve: the best so far stands.
    }
  }

  bool found() const { return have_; }
  const Eigen::MatrixXd& best_setpoints() const { return best_setpoints_; }

  PlantGrade result() const {
    if (!have_) throw std::runtime_error("plant grade: no start gave a valid simulated trial");
    PlantGrade g = best_;
    g.evaluations = evaluations_;
    return g;
  }

 private:
  const PlantSetup& plant_;
  PlantSetup host_;
  const GradeRequest& q_;
  PlantGrade best_;
  bool have_ = false;
  double worst_ = 0.0, best_score_ = 0.0;
  int evaluations_ = 0, harmonics_ = 1;
  Eigen::MatrixXd best_setpoints_, around_start_;

  Eigen::MatrixXd scaled_and_shifted(const std::vector<double>& p) const {
    const Eigen::Index n = around_start_.rows(), m = around_start_.cols();
    Eigen::MatrixXd u(n, m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const double shift = i == 0 ? 0.0 : p[static_cast<std::size_t>(m + i - 1)];
      const Eigen::Index lag =
          static_cast<Eigen::Index>(std::lround(shift * static_cast<double>(n)));
      for (Eigen::Index k = 0; k < n; ++k)
        u(k, i) = p[static_cast<std::size_t>(i)] * around_start_(((k - lag) % n + n) % n, i);
    }
    return u;
  }
};

}  // namespace

PlantGrade grade_plant(const PlantSetup& plant, const GradeRequest& q, const fs::path& cache_dir) {
  const fs::path file = cache_dir / ("plant-optimum-" + cache_key(q) + ".json");
  if (fs::exists(file)) {
    try {
      const json d = json::parse(std::ifstream(file));
      PlantGrade g;
      g.command = optimizer::parse_gait_json(d.at("command"), file.string());
      g.efficiency = d.at("efficiency").get<double>();
      g.evaluations = d.at("evaluations").get<int>();
      g.cached = true;
      return g;
    } catch (const std::exception&) {
      // A damaged cache entry is searched again and rewritten.
    }
  }
  // Each start as given, then the fundamental of every actuator from each start (few dimensions:
  // the search goes far), then every harmonic asked for from the best of those.
  GradeSearch search(plant, q);
  for (const auto& s : q.starts) search.score(s);  // each start as it is, harmonics and all
  for (const auto& s : q.starts) search.from(s, 1, q.evaluations_per_start);
  if (search.found() && q.harmonics > 1)
    search.from(search.best_setpoints(), q.harmonics, q.evaluations_per_start);
  if (search.found() && q.subspace_evaluations > 0) {
    const Eigen::MatrixXd best = search.best_setpoints();
    search.around(best, q.subspace_evaluations);
  }
  PlantGrade g = search.result();
  std::error_code ec;
  fs::create_directories(cache_dir, ec);
  if (!ec) {
    try {
      optimizer::write_json_file(file, {{"command", optimizer::to_json(g.command)},
                                        {"efficiency", g.efficiency},
                                        {"evaluations", g.evaluations}});
    } catch (const std::exception&) {
      // No cache (a read-only home, say): the grade stands, the next run searches again.
    }
  }
  return g;
}

fs::path default_cache_dir() {
  if (const char* d = std::getenv("SWIMBENCH_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "swimbench";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache/swimbench";
  return fs::temp_directory_path() / "swimbench-cache";
}

}  // namespace swimbench::bench
