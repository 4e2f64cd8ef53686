#include "swimbench/bench/trial/experiment_identification.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "swimbench/bench/trial/command_planner.hpp"
#include "swimbench/bench/trial/experiment.hpp"
#include "swimbench/bench/trial/frequency_response.hpp"
#include "swimbench/bench/trial/objective.hpp"
#include "swimbench/bench/trial/trial_details.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;
namespace opt = swimbench::optimizer;
using nlohmann::json;

// Under `energy`, a trial must swim at least this far per cycle (body lengths) to count in full,
// however little the open loop swam: smaller strokes are lost in the camera's noise.
constexpr double kMinUsefulDisplacement = 0.01;
constexpr double kFloorMargin = 0.1;  // least relative margin a plan keeps above the floor

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Each actuator's joules per modelled work (least squares through zero over the trials that
// measured every actuator), or none when any actuator lacks the evidence for its own: then the
// common scale serves them all rather than a guessed one.
std::vector<double> fit_actuator_scales(const ResponseModel& model, const ExperimentEvidence& e) {
  const std::size_t m = static_cast<std::size_t>(model.footprints.cols());
  std::vector<double> num(m, 0.0), den(m, 0.0);
  std::vector<int> trials(m, 0);
  for (std::size_t t = 0; t < e.actuators.size() && t < e.actuator_energies.size(); ++t) {
    const std::vector<double>& measured = e.actuator_energies[t];
    if (measured.size() != m) continue;
    const std::vector<double> w = modelled_actuator_work(model, e.actuators[t].setpoints);
    for (std::size_t i = 0; i < m; ++i)
      if (std::isfinite(measured[i]) && std::isfinite(w[i]) && w[i] > 0)
        num[i] += w[i] * measured[i], den[i] += w[i] * w[i], ++trials[i];
  }
  std::vector<double> scale(m);
  for (std::size_t i = 0; i < m; ++i) {
    if (trials[i] < 2 || !(num[i] > 0)) return {};
    scale[i] = num[i] / den[i];
  }
  return scale;
}

}  // namespace

// Clamped as the client's envelope clamps them, which is what the robot really got.
Eigen::MatrixXd sent_setpoints(const PlantSetup& plant, const opt::GaitFile& command) {
  return command_setpoints(plant, command, kSetpointSamples).cwiseMax(-1.0).cwiseMin(1.0);
}

void ExperimentEvidence::add(const Eigen::MatrixXd& field, Eigen::MatrixXd setpoints, double joules,
                             double displacement, const opt::FluidModel& model_fluid,
                             std::vector<double> actuator_joules) {
  actuators.push_back({field, std::move(setpoints)});
  energies.push_back(joules);
  actuator_energies.push_back(std::move(actuator_joules));
  displacements.push_back(displacement);
  // A trial that hardly moved says little about the drag.
  if (model_fluid.re != opt::Regime::Low || std::abs(displacement) <= 0.01) return;
  try {
    drag_ratios.push_back(identify_drag_ratio(field, displacement, model_fluid));
  } catch (const IdentificationError&) {
  }
}

ExperimentEvidence gather_evidence(const std::vector<StoredTrial>& trials, const PlantSetup& plant,
                                   const opt::FluidModel& model_fluid) {
  ExperimentEvidence e;
  for (const auto& t : trials) {
    if (!t.valid || t.kind == TrialKind::kPlantOptimum) continue;
    const json d = json::parse(t.details, nullptr, false);
    if (d.is_discarded() || !d.contains("command") || !d.contains("field")) continue;
    const Eigen::MatrixXd field = matrix_from_json(d["field"]);
    if (field.size() == 0) continue;
    const opt::GaitFile command = opt::parse_gait_json(d["command"], "trial command");
    const json energy = d.value("objectives", json::object()).value("energy", json::object());
    const json joules = energy.value("energy_per_cycle_j", json(nullptr));
    std::vector<double> each;
    for (const json& j : energy.value("actuator_energy_per_cycle_j", json::array()))
      each.push_back(j.is_number() ? j.get<double>() : std::nan(""));
    e.add(field, sent_setpoints(plant, command),
          joules.is_number() ? joules.get<double>() : std::nan(""), t.displacement, model_fluid,
          std::move(each));
  }
  return e;
}

Eigen::MatrixXd footprint_matrix(const opt::Design& shapes, int points) {
  Eigen::MatrixXd f(points, static_cast<Eigen::Index>(shapes.size()));
  for (int j = 0; j < points; ++j)
    for (std::size_t i = 0; i < shapes.size(); ++i)
      f(j, static_cast<Eigen::Index>(i)) =
          shapes[i].curvature(static_cast<double>(j) / (points - 1));
  return f;
}

std::optional<ResponseModel> identified_model(const ExperimentConfig& cfg, const PlantSetup& host,
                                              const ExperimentEvidence& e,
                                              const opt::FluidModel& fluid, double floor,
                                              std::string& why) {
  try {
    ResponseModel model;
    model.response = identify_frequency_response(e.actuators, kIdentifiedHarmonics, cfg.period_s);
    model.fluid = fluid;
    if (!e.drag_ratios.empty()) model.fluid.drag_ratio = median(e.drag_ratios);
    model.objective = cfg.objective;
    model.min_displacement = floor;
    model.footprints = footprint_matrix(host.plant.actuator_shapes, model.response.points());
    std::vector<std::pair<double, double>> work, displacement;
    for (std::size_t t = 0; t < e.actuators.size(); ++t) {
      work.emplace_back(modelled_work(model, e.actuators[t].setpoints), e.energies[t]);
      displacement.emplace_back(modelled_displacement(model, e.actuators[t].setpoints),
                                e.displacements[t]);
    }
    model.joules_per_work = fit_scale(work);
    model.displacement_scale = fit_scale(displacement);
    model.actuator_joules_per_work = fit_actuator_scales(model, e);
    // The plan aims above the floor by what the model's displacement misses: a plan on the floor's
    // ridge that swims a little less than predicted would count almost nothing.
    model.min_displacement =
        floor * (1 + std::clamp(relative_fit_residual(displacement, model.displacement_scale),
                                kFloorMargin, 3 * kFloorMargin));
    if (model.response.relative_residual() > kPoorResponseFit) {
      char b[200];
      std::snprintf(b, sizeof b,
                    "the identified response leaves %.0f %% of the measured fields unexplained "
                    "(above %.0f %%): not planning on it; measured steps next",
                    100 * model.response.relative_residual(), 100 * kPoorResponseFit);
      why = b;
      return std::nullopt;
    }
    return model;
  } catch (const IdentificationError& ex) {
    why = std::string("identification skipped: ") + ex.what();
    return std::nullopt;
  }
}

double experiment_floor(const ExperimentConfig& cfg, double open_loop_displacement) {
  if (cfg.min_displacement) return *cfg.min_displacement;
  if (cfg.objective == Objective::Energy && std::isfinite(open_loop_displacement))
    return std::max(kMinUsefulDisplacement, 0.5 * std::abs(open_loop_displacement));
  return 0.0;
}

std::optional<ResponseModel> identified_model(const StoredExperiment& e, std::string& why) {
  return identified_model(e.config, e.host, gather_evidence(e.trials, e.host, e.start.fluid),
                          e.start.fluid, e.floor, why);
}

StoredExperiment read_stored_experiment(const fs::path& dir) {
  if (!TrialStore::exists((dir / "trials.sqlite").string()) || !fs::exists(dir / "config.yaml"))
    throw ExperimentError(dir.string() + " holds no experiment (no trials.sqlite and config.yaml)");
  StoredExperiment e;
  e.config = read_experiment_config((dir / "config.yaml").string(), dir);
  e.plant = read_plant_config(e.config.plant.string());
  e.host = host_view(e.config, e.plant);
  e.start = opt::read_gait_file(e.config.gait);
  e.trials = TrialStore::read_only((dir / "trials.sqlite").string()).trials();
  BestTrial ranking;
  for (const auto& t : e.trials) {
    if (t.kind == TrialKind::kPlantOptimum || !t.valid) continue;
    // The floor comes from the open-loop trial (the first), when valid, as the run set it.
    if (t.index == 0) e.floor = experiment_floor(e.config, t.displacement);
    if (ranking.offer(t.efficiency, floored_efficiency(t.efficiency, t.displacement, e.floor)))
      e.best_trial = t.index;
  }
  e.sign = ranking.sign();
  if (ranking.have()) e.best_efficiency = ranking.score();
  return e;
}

}  // namespace swimbench::bench
