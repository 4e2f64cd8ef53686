#include "swimbench/optimizer/swimmer_catalog.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "swimbench/optimizer/evaluation.hpp"

namespace swimbench::optimizer {

namespace {
constexpr double kPi = std::numbers::pi;

std::vector<double> circle_row(double amplitude, int n, double phase) {
  std::vector<double> r;
  for (int j = 0; j < n; ++j) r.push_back(amplitude * std::cos(2 * kPi * j / n - phase));
  return r;
}

// A mode resampled as a natural spline through n control points (exact for spline modes on the
// same knots, an interpolant otherwise).
ShapeMode as_spline(const ShapeMode& m, int n) {
  if (m.type() == ModeType::Joint)
    throw std::invalid_argument("a joint mode cannot seed a continuum design");
  std::vector<double> cp;
  for (int j = 0; j < n; ++j) cp.push_back(m.curvature(static_cast<double>(j) / (n - 1)));
  return ShapeMode::spline(std::move(cp));
}

std::vector<double> resample(const std::vector<double>& row, int n) {
  const PeriodicCubicSpline sp(row);
  std::vector<double> out;
  for (int q = 0; q < n; ++q) out.push_back(sp.value(static_cast<double>(q) / n));
  return out;
}
}  // namespace

SwimmerKind parse_swimmer(const std::string& name, int control_points) {
  using F = SwimmerKind::Family;
  if (name == "three-link") return {F::ThreeLink, 2, name};
  if (name == "serpenoid") return {F::Serpenoid, 2, name};
  if (name == "flexible") return {F::Flexible, control_points, name};
  if (name.rfind("modes:", 0) == 0) {
    try {
      std::size_t used = 0;
      const int n = std::stoi(name.substr(6), &used);
      if (used == name.size() - 6 && n >= 1 && n <= 16) return {F::Modes, n, name};
    } catch (const std::exception&) {
    }
  }
  throw std::invalid_argument(
      "unknown swimmer '" + name +
      "' (expected three-link, serpenoid, modes:N with N in 1..16, or flexible)");
}

GaitFile starting_design(const SwimmerKind& kind, const FluidModel& fluid, int n,
                         const std::optional<GaitFile>& seed) {
  using F = SwimmerKind::Family;
  GaitFile f;
  f.fluid = fluid;
  switch (kind.family) {
    case F::ThreeLink:
      f.modes = {ShapeMode::joint(1.0 / 3.0), ShapeMode::joint(2.0 / 3.0)};
      f.gait = {circle_row(1.0, n, 0.0), circle_row(1.0, n, -kPi / 2)};
      return f;
    case F::Serpenoid:
      f.modes = {ShapeMode::fourier(1, FourierPhase::Cos),
                 ShapeMode::fourier(1, FourierPhase::Sin)};
      f.gait = {circle_row(4.0, n, 0.0), circle_row(4.0, n, -kPi / 2)};
      return f;
    case F::Modes: {
      const GaitFile base = seed ? *seed : starting_design(parse_swimmer("serpenoid"), fluid, n);
      if (static_cast<int>(base.modes.size()) > kind.modes)
        throw std::invalid_argument("the seed has more modes than " + kind.name);
      for (std::size_t i = 0; i < base.modes.size(); ++i) {
        f.modes.push_back(as_spline(base.modes[i], n));
        f.gait.push_back(resample(base.gait[i], n));
      }
      // Extra modes start as higher harmonics with a small shape variable.
      for (int k = static_cast<int>(f.modes.size()); k < kind.modes; ++k) {
        f.modes.push_back(
            as_spline(ShapeMode::fourier(k, k % 2 ? FourierPhase::Sin : FourierPhase::Cos), n));
        f.gait.push_back(circle_row(0.1, n, kPi * k / kind.modes));
      }
      return f;
    }
    case F::Flexible: {
      const GaitFile base = seed ? *seed : starting_design(parse_swimmer("serpenoid"), fluid, n);
      // Unit modes at s_j carry the seed's curvature there: b_j(t) = sum_i kappa_i(s_j) b_i(t).
      f.modes = unit_spline_modes(kind.modes);
      const Gait g = base.make_gait();
      for (int j = 0; j < kind.modes; ++j) {
        std::vector<double> row(n, 0.0);
        const double s = static_cast<double>(j) / (kind.modes - 1);
        for (int q = 0; q < n; ++q) {
          const Eigen::VectorXd b = g.shape(static_cast<double>(q) / n);
          for (std::size_t i = 0; i < base.modes.size(); ++i) {
            if (base.modes[i].type() == ModeType::Joint)
              throw std::invalid_argument("a joint mode cannot seed the flexible swimmer");
            row[q] += base.modes[i].curvature(s) * b(static_cast<int>(i));
          }
        }
        f.gait.push_back(row);
      }
      return f;
    }
  }
  return f;
}

std::vector<bool> free_modes(const SwimmerKind& kind) {
  return std::vector<bool>(kind.modes, kind.design_is_free());
}

void check_fits(const SwimmerKind& kind, const GaitFile& init) {
  using F = SwimmerKind::Family;
  const int m = static_cast<int>(init.modes.size());
  if (m != kind.modes)
    throw std::invalid_argument("the init file has " + std::to_string(m) + " modes, " + kind.name +
                                " has " + std::to_string(kind.modes));
  for (const auto& mode : init.modes) {
    if (kind.family == F::ThreeLink && mode.type() != ModeType::Joint)
      throw std::invalid_argument("three-link needs two joint modes in the init file");
    if (kind.family == F::Serpenoid && mode.type() != ModeType::Fourier)
      throw std::invalid_argument("serpenoid needs two fourier modes in the init file");
    if ((kind.family == F::Modes || kind.family == F::Flexible) && mode.type() != ModeType::Spline)
      throw std::invalid_argument(kind.name + " needs spline modes in the init file");
  }
}

GaitFile start_from_init(const SwimmerKind& kind, const FluidModel& fluid, int control_points,
                         GaitFile init, int segments) {
  init.fluid = fluid;
  require_body_shapes(SwimmerModel(init.modes, init.fluid, segments), init.make_gait());
  // A lower-order optimum seeds a higher-order swimmer; one with the same modes continues.
  if (kind.design_is_free() || kind.family == SwimmerKind::Family::Flexible)
    return starting_design(kind, fluid, control_points, init);
  check_fits(kind, init);
  return init;
}

}  // namespace swimbench::optimizer
