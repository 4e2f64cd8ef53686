#include "swimbench/optimizer/co_optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <nlopt.hpp>
#include <stdexcept>
#include <thread>

#include "swimbench/optimizer/efficiency_gradient.hpp"
#include "swimbench/optimizer/self_collision.hpp"

namespace swimbench::optimizer {

namespace {

// What one design-and-gait point yields: displacement, cost, collision aggregate.
struct Sample {
  SE2 displacement;
  double cost = 0.0, collision = 0.0, min_distance = 0.0;
};

// Values at x and their central-difference gradients. The perturbed points are integrated on
// the step schedule chosen at x, so every difference compares the same discrete function.
struct Probe {
  Eigen::VectorXd x;
  Sample at;
  Eigen::Matrix<double, 3, Eigen::Dynamic> d_displacement;  // d(x, y, theta) / dx_k
  Eigen::RowVectorXd d_cost, d_collision;
};

class Problem {
 public:
  Problem(const DesignVariables& v, const OptimizeOptions& o) : vars_(v), opt_(o) {}

  // `motion` false: the collision aggregate only.
  Sample sample(const Eigen::VectorXd& x, const std::vector<double>* schedule,
                std::vector<double>* chosen, bool motion = true) const {
    const GaitFile f = vars_.to_file(x);
    const SwimmerModel model(f.modes, f.fluid, opt_.segments);
    const Gait gait = f.make_gait();
    Sample s;
    if (motion) {
      if (schedule) {
        s.displacement = displacement_on_schedule(model, gait, *schedule);
      } else {
        auto r = exact_displacement(model, gait, opt_.tolerance);
        s.displacement = r.displacement;
        if (chosen) *chosen = std::move(r.step_times);
      }
      s.cost = gait_cost(model, gait, opt_.time_samples);
    }
    if (opt_.clearance > 0.0) {
      SelfCollisionOptions co;
      co.clearance = opt_.clearance;
      const auto c = self_collision(model, gait, co);
      s.collision = c.aggregate;
      s.min_distance = c.min_distance;
    }
    return s;
  }

  const Probe& probe(const double* xp, int n) {
    Eigen::Map<const Eigen::VectorXd> x(xp, n);
    if (cache_.x.size() == n && cache_.x == x) return cache_;
    Probe p;
    p.x = x;
    p.d_displacement.setZero(3, n);
    p.d_cost.setZero(n);
    p.d_collision.setZero(n);
    std::vector<double> schedule;
    const bool bracket = opt_.gradient == GradientKind::kLieBracket;
    const bool exact = opt_.gradient == GradientKind::kExact || bracket;
    if (exact) {
      GradientOptions go;
      go.segments = opt_.segments;
      go.time_samples = opt_.time_samples;
      go.tolerance = opt_.tolerance;
      go.displacement_gradient = !bracket;
      const PartsGradient g = parts_gradient(vars_, p.x, go);
      p.at = sample(p.x, nullptr, nullptr, false);
      p.at.displacement = g.displacement;
      p.at.cost = g.cost;
      p.d_displacement = g.displacement_gradient;
      p.d_cost = g.cost_gradient;
      evaluations_ += 1;
      if (bracket) p.d_displacement = bracket_gradient(p.x);
    } else {
      p.at = sample(p.x, nullptr, &schedule);
    }
    // The collision aggregate's gradient only where the constraint is within reach (it is flat
    // elsewhere): exact with exact gradients, else by central differences with the rest.
    const bool collision_near = opt_.clearance > 0.0 && p.at.collision > -opt_.clearance;
    if (exact && collision_near) {
      SelfCollisionOptions co;
      co.clearance = opt_.clearance;
      p.d_collision = self_collision_gradient(vars_, p.x, opt_.segments, co).gradient;
    }
    if (!exact) {
      auto work = [&](int first, int stride) {
        for (int k = first; k < n; k += stride) {
          const double h = 1e-6 * std::max(1.0, std::abs(p.x(k)));
          Eigen::VectorXd xk = p.x;
          xk(k) += h;
          const Sample plus = sample(xk, &schedule, nullptr);
          xk(k) = p.x(k) - h;
          const Sample minus = sample(xk, &schedule, nullptr);
          p.d_collision(k) = (plus.collision - minus.collision) / (2 * h);
          for (Direction d : {Direction::X, Direction::Y, Direction::Theta})
            p.d_displacement(static_cast<int>(d), k) =
                (component(plus.displacement, d) - component(minus.displacement, d)) / (2 * h);
          p.d_cost(k) = (plus.cost - minus.cost) / (2 * h);
        }
      };
      const int threads = std::max(1, opt_.threads);
      std::vector<std::thread> pool;
      for (int t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
      work(0, threads);
      for (auto& th : pool) th.join();
      evaluations_ += 1 + 2 * n;
    }
    cache_ = std::move(p);
    return cache_;
  }

  // The paper's search direction: d(x, y, theta)/dx of exp(Lie-bracket estimate), by central
  // differences of the estimate (a smooth function of x: fixed quadrature, no step control).
  Eigen::Matrix<double, 3, Eigen::Dynamic> bracket_gradient(const Eigen::VectorXd& x) const {
    const int n = static_cast<int>(x.size());
    Eigen::Matrix<double, 3, Eigen::Dynamic> d(3, n);
    auto estimate = [&](const Eigen::VectorXd& y) {
      const GaitFile f = vars_.to_file(y);
      const SwimmerModel model(f.modes, f.fluid, opt_.segments);
      return SE2::exp(lie_bracket_estimate(model, f.make_gait(), opt_.time_samples));
    };
    auto work = [&](int first, int stride) {
      for (int k = first; k < n; k += stride) {
        const double h = 1e-6 * std::max(1.0, std::abs(x(k)));
        Eigen::VectorXd xk = x;
        xk(k) += h;
        const SE2 plus = estimate(xk);
        xk(k) = x(k) - h;
        const SE2 minus = estimate(xk);
        for (Direction dir : {Direction::X, Direction::Y, Direction::Theta})
          d(static_cast<int>(dir), k) = (component(plus, dir) - component(minus, dir)) / (2 * h);
      }
    };
    const int threads = std::max(1, opt_.threads);
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
    work(0, threads);
    for (auto& th : pool) th.join();
    return d;
  }

  // d(signed efficiency)/dx from the probe's parts.
  Eigen::RowVectorXd efficiency_gradient(const Probe& p) const {
    const int d = static_cast<int>(opt_.direction);
    const double disp = component(p.at.displacement, opt_.direction), cost = p.at.cost;
    return sign_ * (p.d_displacement.row(d) / cost - disp / (cost * cost) * p.d_cost);
  }

  // The objective: signed efficiency, so the search keeps the initial direction of travel.
  double efficiency(const Sample& s) const {
    return sign_ * component(s.displacement, opt_.direction) / s.cost;
  }

  void set_sign(double s) { sign_ = s; }
  int evaluations() const { return evaluations_; }
  const DesignVariables& vars() const { return vars_; }
  const OptimizeOptions& options() const { return opt_; }

 private:
  const DesignVariables& vars_;
  const OptimizeOptions& opt_;
  Probe cache_;
  double sign_ = 1.0;
  int evaluations_ = 0;
};

// NLopt returns only points it deems feasible to its own tolerances, and SLSQP meets equality
// constraints only approximately, so the search keeps its own record of the best feasible point.
// The mode scale does not count for feasibility: it changes nothing physical and is restored
// exactly at the end.
struct Context {
  Problem* problem = nullptr;
  std::chrono::steady_clock::time_point start;
  int iteration = 0;
  double best = 0.0;  // best feasible objective so far
  Eigen::VectorXd best_x;
  static constexpr double kFeasible = 1e-6;

  bool feasible(const Sample& s) const {
    const auto& o = problem->options();
    if (o.clearance > 0.0 && s.collision > kFeasible) return false;
    if (o.straight)
      for (Direction d : {Direction::X, Direction::Y, Direction::Theta})
        if (d != o.direction && std::abs(component(s.displacement, d)) > kFeasible) return false;
    return true;
  }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  const Probe& p = ctx->problem->probe(x, static_cast<int>(n));
  const double f = ctx->problem->efficiency(p.at);
  if (grad) {
    const Eigen::RowVectorXd g = ctx->problem->efficiency_gradient(p);
    for (unsigned k = 0; k < n; ++k) grad[k] = g(k);
  }
  ++ctx->iteration;
  if (ctx->feasible(p.at) && (ctx->best_x.size() == 0 || f > ctx->best)) {
    ctx->best = f;
    ctx->best_x = p.x;
  }
  if (ctx->problem->options().progress) {
    OptimizeProgress pr;
    pr.iteration = ctx->iteration;
    pr.efficiency = f;
    pr.best = ctx->best;
    pr.min_distance = p.at.min_distance;
    pr.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx->start).count();
    ctx->problem->options().progress(pr);
  }
  return f;
}

double collision_constraint(unsigned n, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  const Probe& p = ctx->problem->probe(x, static_cast<int>(n));
  if (grad)
    for (unsigned k = 0; k < n; ++k) grad[k] = p.d_collision(k);
  return p.at.collision;
}

struct OtherDirection {
  Context* ctx;
  Direction d;
};

double other_direction_constraint(unsigned n, const double* x, double* grad, void* data) {
  auto* od = static_cast<OtherDirection*>(data);
  const Probe& p = od->ctx->problem->probe(x, static_cast<int>(n));
  if (grad)
    for (unsigned k = 0; k < n; ++k) grad[k] = p.d_displacement(static_cast<int>(od->d), k);
  return component(p.at.displacement, od->d);
}

struct ModeScale {
  int offset, length;            // the mode's control points in x
  int gait_offset, gait_length;  // its shape variable's
};

// Moves a mode and its shape variable to RMS 1 against each other: the same body, so nothing
// physical changes.
void to_unit_scale(Eigen::VectorXd& x, const ModeScale& s) {
  const double rms = std::sqrt(x.segment(s.offset, s.length).squaredNorm() / s.length);
  if (!(rms > 0.0)) return;
  x.segment(s.offset, s.length) /= rms;
  x.segment(s.gait_offset, s.gait_length) *= rms;
}

// A mode and its shape variable trade scale freely: fix each free mode's RMS control point to 1.
double mode_scale_constraint(unsigned n, const double* x, double* grad, void* data) {
  const auto* ms = static_cast<ModeScale*>(data);
  double sum = 0.0;
  for (int j = 0; j < ms->length; ++j) sum += x[ms->offset + j] * x[ms->offset + j];
  if (grad) {
    for (unsigned k = 0; k < n; ++k) grad[k] = 0.0;
    for (int j = 0; j < ms->length; ++j)
      grad[ms->offset + j] = 2.0 * x[ms->offset + j] / ms->length;
  }
  return sum / ms->length - 1.0;
}

nlopt::algorithm algorithm_of(const std::string& name) {
  if (name == "slsqp") return nlopt::LD_SLSQP;
  if (name == "mma") return nlopt::LD_MMA;
  if (name == "ccsaq") return nlopt::LD_CCSAQ;
  if (name == "lbfgs")
    return nlopt::AUGLAG;  // LBFGS inside an augmented Lagrangian for the constraints
  throw std::invalid_argument("unknown algorithm '" + name +
                              "' (expected slsqp, mma, ccsaq or lbfgs)");
}

std::string termination(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached (optimality: objective change below tolerance)";
    case nlopt::XTOL_REACHED:
      return "xtol reached (step size below tolerance)";
    case nlopt::MAXEVAL_REACHED:
      return "maxeval reached";
    case nlopt::MAXTIME_REACHED:
      return "maxtime reached";
    default:
      return "nlopt result " + std::to_string(static_cast<int>(r));
  }
}

nlopt::opt make_optimizer(nlopt::algorithm alg, int n, const OptimizeOptions& options) {
  nlopt::opt opt(alg, static_cast<unsigned>(n));
  if (alg == nlopt::AUGLAG) {
    nlopt::opt local(nlopt::LD_LBFGS, static_cast<unsigned>(n));
    local.set_xtol_rel(options.xtol_rel);
    local.set_ftol_rel(options.ftol_rel);
    opt.set_local_optimizer(local);
  }
  return opt;
}

// |gait value| <= bound on every knot (the modes' control points stay free); x starts inside.
void bound_the_gait(nlopt::opt& opt, const DesignVariables& vars, double bound,
                    Eigen::VectorXd& x) {
  const auto n = static_cast<std::size_t>(vars.size());
  std::vector<double> lo(n, -HUGE_VAL), hi(n, HUGE_VAL);
  for (std::size_t i = 0; i < vars.start().gait.size(); ++i)
    for (std::size_t k = 0; k < vars.start().gait[i].size(); ++k) {
      const auto j = static_cast<std::size_t>(vars.gait_offset(static_cast<int>(i))) + k;
      lo[j] = -bound;
      hi[j] = bound;
      x(static_cast<Eigen::Index>(j)) = std::clamp(x(static_cast<Eigen::Index>(j)), lo[j], hi[j]);
    }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
}

std::string gradient_description(GradientKind gradient, Regime re) {
  if (gradient == GradientKind::kLieBracket)
    return "lie-bracket (displacement from the Lie-bracket estimate; cost as exact)";
  if (gradient == GradientKind::kDifferences)
    return "central differences on a frozen integration schedule";
  return re == Regime::Low
             ? "exact (SE(2) variation of the displacement, derivative of the cost; adjoint of "
               "the body quadrature)"
             : "exact (SE(2) variation of the displacement, derivative of the cost with the "
               "metric's second derivatives along bdot and M^-1 F by dual numbers; adjoint of "
               "the body quadrature)";
}

// The optimum's file, its evaluation as `evaluate` gives it, and its self-clearance.
OptimizationResult result_at(const DesignVariables& vars, const OptimizeOptions& options,
                             const Eigen::VectorXd& best) {
  OptimizationResult r;
  r.file = vars.to_file(best);
  const SwimmerModel model(r.file.modes, r.file.fluid, options.segments);
  EvaluationOptions eo;
  eo.direction = options.direction;
  eo.time_samples = options.time_samples;
  eo.tolerance = options.tolerance;
  eo.check_body_shapes = options.clearance > 0.0;
  r.evaluation = evaluate(model, r.file.make_gait(), eo);
  SelfCollisionOptions co;
  if (options.clearance > 0.0) co.clearance = options.clearance;
  r.min_distance = self_collision(model, r.file.make_gait(), co).min_distance;
  r.algorithm = options.algorithm;
  r.gradient = gradient_description(options.gradient, r.file.fluid.re);
  return r;
}

}  // namespace

const char* describe(GradientKind kind) {
  switch (kind) {
    case GradientKind::kExact:
      return "exact";
    case GradientKind::kLieBracket:
      return "lie-bracket";
    case GradientKind::kDifferences:
      return "differences";
  }
  return "exact";
}

GradientKind parse_gradient_kind(const std::string& text) {
  for (GradientKind k :
       {GradientKind::kExact, GradientKind::kLieBracket, GradientKind::kDifferences})
    if (text == describe(k)) return k;
  throw std::invalid_argument("unknown gradient '" + text +
                              "' (expected exact, lie-bracket or differences)");
}

void check_algorithm(const std::string& name) {
  (void)algorithm_of(name);
}

OptimizationResult co_optimize(const DesignVariables& vars, const OptimizeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Problem problem(vars, options);
  const int n = vars.size();
  Eigen::VectorXd x = vars.initial();
  {
    const Sample s0 = problem.sample(x, nullptr, nullptr);
    problem.set_sign(component(s0.displacement, options.direction) < 0.0 ? -1.0 : 1.0);
  }
  const nlopt::algorithm alg = algorithm_of(options.algorithm);
  const bool equality_ok = alg == nlopt::LD_SLSQP || alg == nlopt::AUGLAG;
  nlopt::opt opt = make_optimizer(alg, n, options);
  Context ctx;
  ctx.problem = &problem;
  ctx.start = start;
  opt.set_max_objective(objective, &ctx);
  if (options.gait_bound > 0.0) bound_the_gait(opt, vars, options.gait_bound, x);
  if (options.clearance > 0.0)
    opt.add_inequality_constraint(collision_constraint, &ctx, 0.1 * Context::kFeasible);

  std::vector<ModeScale> scales;
  for (std::size_t i = 0; i < vars.start().modes.size(); ++i)
    if (vars.mode_length(static_cast<int>(i)) > 0)
      scales.push_back(
          {vars.mode_offset(static_cast<int>(i)), vars.mode_length(static_cast<int>(i)),
           vars.gait_offset(static_cast<int>(i)), static_cast<int>(vars.start().gait[i].size())});
  std::vector<OtherDirection> others;
  if (options.straight)
    for (Direction d : {Direction::X, Direction::Y, Direction::Theta})
      if (d != options.direction) others.push_back({&ctx, d});
  if ((!scales.empty() || !others.empty()) && !equality_ok)
    throw std::invalid_argument(
        "algorithm '" + options.algorithm +
        "' takes no equality constraints: use slsqp or lbfgs for co-optimised modes or --straight");
  for (auto& s : scales) {
    to_unit_scale(x, s);  // start on the constraint
    opt.add_equality_constraint(mode_scale_constraint, &s, 1e-8);
  }
  for (auto& o : others)
    opt.add_equality_constraint(other_direction_constraint, &o, 0.1 * Context::kFeasible);
  opt.set_xtol_rel(options.xtol_rel);
  opt.set_ftol_rel(options.ftol_rel);
  opt.set_maxeval(options.max_evaluations);

  std::vector<double> xv(x.data(), x.data() + n);
  double fval = 0.0;
  std::string term;
  try {
    term = termination(opt.optimize(xv, fval));
  } catch (const nlopt::roundoff_limited&) {
    term = "roundoff limited (no further progress possible at this precision)";
  } catch (const nlopt::forced_stop&) {
    term = "forced stop";
  }
  Eigen::VectorXd best =
      ctx.best_x.size() == n ? ctx.best_x : Eigen::Map<Eigen::VectorXd>(xv.data(), n);
  if (ctx.best_x.size() != n) term += "; no feasible point found, the last iterate is returned";
  for (const auto& s : scales) to_unit_scale(best, s);  // back on RMS 1 exactly

  OptimizationResult r = result_at(vars, options, best);
  r.iterations = ctx.iteration;
  r.evaluations = problem.evaluations();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.termination = term;
  return r;
}

}  // namespace swimbench::optimizer
