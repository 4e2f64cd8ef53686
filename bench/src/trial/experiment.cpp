#include "swimbench/bench/trial/experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>

#include "swimbench/bench/plant/actuate_config.hpp"
#include "swimbench/bench/trial/actuator_identification.hpp"
#include "swimbench/bench/trial/command_planner.hpp"
#include "swimbench/bench/trial/experiment_identification.hpp"
#include "swimbench/bench/trial/experiment_lock.hpp"
#include "swimbench/bench/trial/frequency_response.hpp"
#include "swimbench/bench/trial/gait_refiner.hpp"
#include "swimbench/bench/trial/response_planner.hpp"
#include "swimbench/bench/trial/trial_details.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;
namespace opt = swimbench::optimizer;
using nlohmann::json;

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::vector<double> flatten(const opt::GaitFile& g) {
  std::vector<double> v;
  for (const auto& row : g.gait) v.insert(v.end(), row.begin(), row.end());
  return v;
}

// What a trial's row keeps beside its numbers: the command, the measured field, trajectory and
// cycles, both objectives (the configured one is the trial's efficiency) and the frame counts.
json trial_evidence(const TrialResult& r, const opt::GaitFile& command, json extra) {
  json d = std::move(extra);
  d["command"] = opt::to_json(command);
  d["field"] = r.valid ? matrix_json(r.measured_field) : json(nullptr);
  json traj = json::array();
  for (const auto& q : r.trajectory) traj.push_back({q[0], q[1], q[2]});
  d["trajectory"] = traj;
  d["cycles"] = {{"displacement", r.cycle_displacement},
                 {"cost", r.cycle_cost},
                 {"efficiency", r.cycle_efficiency}};
  // Both objectives for every trial; the configured one is the trial's efficiency.
  auto finite = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  d["objectives"] = {
      {"geometric",
       {{"cost", finite(r.cost)}, {"efficiency", finite(r.valid ? r.efficiency : NAN)}}},
      {"energy",
       {{"energy_per_cycle_j", finite(r.energy_per_cycle)},
        {"efficiency", finite(r.energy_efficiency)},
        {"actuator_energy_per_cycle_j", r.actuator_energy_per_cycle},
        {"truth_energy_per_cycle_j", finite(r.truth_energy_per_cycle)}}}};
  d["frames"] = r.frames;
  d["valid_frames"] = r.valid_frames;
  d["aborted"] = r.aborted;
  return d;
}

class TrialRunner {
 public:
  TrialRunner(const ExperimentConfig& cfg, const PlantSetup& plant, opt::Design host_shapes,
              const opt::FluidModel& fluid, TrialStore& store, const ExperimentHooks& hooks,
              std::optional<vision::CameraCalibration> tracking)
      : cfg_(cfg),
        plant_(plant),
        host_shapes_(std::move(host_shapes)),
        fluid_(fluid),
        store_(store),
        hooks_(hooks),
        done_(store.trials()),
        t0_(std::chrono::steady_clock::now()),
        tracking_(std::move(tracking)) {}

  // Runs trial `next` (or returns it from the store when resuming). `counts`: part of the
  // budget and a candidate for the best (the grading trial is neither).
  StoredTrial run(TrialKind kind, const opt::GaitFile& command, json extra, bool counts = true) {
    const int i = next_++;
    const std::vector<double> p = flatten(command);
    StoredTrial t;
    bool stored = false;
    if (i < static_cast<int>(done_.size())) {
      t = done_[static_cast<std::size_t>(i)];
      bool same = t.kind == kind && t.parameters.size() == p.size();
      for (std::size_t k = 0; same && k < p.size(); ++k)
        same = std::abs(t.parameters[k] - p[k]) <= 1e-9 * (1.0 + std::abs(p[k]));
      // Every decision is a function of the stored trials: a mismatch is a different experiment.
      if (!same)
        throw ExperimentError("trial " + std::to_string(i) + " in the store (" + describe(t.kind) +
                              ") is not the one this experiment runs next (" + describe(kind) +
                              ")");
      stored = true;
    } else {
      t = measure(i, kind, command, std::move(extra));
    }
    if (counts && t.valid) {
      if (i == 0) set_floor(t.displacement);
      if (ranking_.offer(t.efficiency, score(t))) {
        best_ = t.efficiency;
        best_displacement_ = t.displacement;
        best_index_ = i;
        best_command_ = command;
      }
    }
    if (hooks_.progress) {
      TrialProgress pr;
      pr.index = i;
      pr.budget = cfg_.trials;
      pr.kind = describe(kind);
      pr.valid = t.valid;
      pr.stored = stored;
      pr.reason = t.reason;
      pr.efficiency = t.efficiency;
      pr.displacement = t.displacement;
      pr.cost = t.cost;
      pr.best = best_;
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
      pr.seconds_left = ran_ > 0 ? elapsed / ran_ * std::max(0, cfg_.trials - i - 1) : 0.0;
      hooks_.progress(pr);
    }
    return t;
  }

  // The search's value of a trial (floored_efficiency with the experiment's floor).
  double score(const StoredTrial& t) const {
    return floored_efficiency(t.efficiency, t.displacement, floor_);
  }
  double floor() const { return floor_; }
  int next() const { return next_; }
  // The command of the next trial when the store already holds it: a resumed run takes it from
  // there instead of planning it again (planning is deterministic, but takes seconds).
  std::optional<opt::GaitFile> stored_command(TrialKind kind) const {
    if (next_ >= static_cast<int>(done_.size())) return std::nullopt;
    if (done_[static_cast<std::size_t>(next_)].kind != kind) return std::nullopt;
    const json d = json::parse(done_[static_cast<std::size_t>(next_)].details, nullptr, false);
    if (d.is_discarded() || !d.contains("command")) return std::nullopt;
    return opt::parse_gait_json(d["command"], "stored trial command");
  }
  json stored_details() const {
    if (next_ >= static_cast<int>(done_.size())) return json::object();
    const json d = json::parse(done_[static_cast<std::size_t>(next_)].details, nullptr, false);
    return d.is_discarded() ? json::object() : d;
  }
  // Two trials in a row that could not start: the robot or a node is gone, and more trials
  // would only fill the store with the same refusal. The experiment stops, resumable.
  static constexpr int kTrialsToGiveUp = 2;
  void note_readiness(const TrialResult& r) {
    unready_in_a_row_ = r.not_started ? unready_in_a_row_ + 1 : 0;
    if (unready_in_a_row_ < kTrialsToGiveUp || !estop_.empty()) return;
    rig_lost_ = true;
    estop_ = "the rig was not ready for " + std::to_string(unready_in_a_row_) +
             " trials in a row (" + r.reason +
             "): bring the robot and its nodes back, then --resume";
  }
  bool rig_lost() const { return rig_lost_; }
  bool stopped() const { return !estop_.empty(); }
  const std::string& stop_reason() const { return estop_; }
  int best_index() const { return best_index_; }
  double best() const { return best_; }
  double best_displacement() const { return best_displacement_; }
  double best_score() const { return ranking_.score(); }
  double sign() const { return ranking_.sign(); }
  const opt::GaitFile& best_command() const { return best_command_; }

 private:
  const ExperimentConfig& cfg_;
  const PlantSetup& plant_;
  opt::Design host_shapes_;  // the lab's model of the actuators, for the host's actuator map
  opt::FluidModel fluid_;
  TrialStore& store_;
  const ExperimentHooks& hooks_;
  std::vector<StoredTrial> done_;
  std::chrono::steady_clock::time_point t0_;
  int next_ = 0, ran_ = 0, best_index_ = -1, unready_in_a_row_ = 0;
  bool rig_lost_ = false;
  BestTrial ranking_;
  double best_ = 0.0, best_displacement_ = 0.0;
  opt::GaitFile best_command_;
  std::string estop_;
  std::optional<vision::CameraCalibration> tracking_;  // the lab's calibration; none: exact
  double floor_ = 0.0;

  // Runs trial i on the rig and records it with its evidence (field, cycles, both objectives).
  StoredTrial measure(int i, TrialKind kind, const opt::GaitFile& command, json extra) {
    TrialSpec spec = trial_spec(command, cfg_.period_s, cfg_.measure_cycles, cfg_.settle_cycles);
    spec.trial = i + 1;
    spec.budget = cfg_.trials;
    spec.kind = describe(kind);
    spec.abort_requested = [this]() -> std::string {
      if (!hooks_.abort_requested) return {};
      std::string why = hooks_.abort_requested();
      if (!why.empty()) estop_ = why;
      return why;
    };
    const SimulatedFaults faults = hooks_.faults ? hooks_.faults(i) : SimulatedFaults{};
    StoredTrial t;
    t.index = i;
    t.kind = kind;
    t.parameters = flatten(command);
    t.started_s = now_s();
    const TrialResult r =
        hooks_.run_trial
            ? hooks_.run_trial(spec, fluid_, faults)
            : run_simulated_trial(plant_, spec, fluid_, faults, SimulatedCamera::Rendered,
                                  &host_shapes_, tracking_ ? &*tracking_ : nullptr);
    t.finished_s = now_s();
    note_readiness(r);
    const bool energy = cfg_.objective == Objective::Energy;
    t.valid = r.valid && (!energy || std::isfinite(r.energy_efficiency));
    t.reason = r.valid && !t.valid ? "no actuator power reported: the energy objective needs it"
                                   : r.reason;
    t.displacement = r.valid ? r.displacement : std::nan("");
    t.cost = t.valid ? (energy ? r.energy_per_cycle : r.cost) : std::nan("");
    t.efficiency = t.valid ? (energy ? r.energy_efficiency : r.efficiency) : std::nan("");
    t.truth_displacement = r.truth_displacement;
    t.predicted_efficiency = predicted_efficiency(command);
    t.details = trial_evidence(r, command, std::move(extra)).dump();
    store_.record(t);
    ++ran_;
    return t;
  }

  // From the configuration, or from the open-loop trial's displacement (energy only).
  void set_floor(double open_loop_displacement) {
    floor_ = experiment_floor(cfg_, open_loop_displacement);
  }
};

// The relative standard error of a trial's displacement over its measured cycles.
double relative_spread(const StoredTrial& t) {
  const json d = json::parse(t.details, nullptr, false);
  if (d.is_discarded() || !d.contains("cycles")) return 0.0;
  const std::vector<double> v = d["cycles"].value("displacement", std::vector<double>{});
  if (v.size() < 2) return 0.0;
  double mean = 0, ss = 0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  return std::abs(mean) > 0 ? sd / std::abs(mean) / std::sqrt(static_cast<double>(v.size())) : 0.0;
}

constexpr int kModelRounds = 6;             // re-identify and re-plan at most this often
constexpr double kIdentifyAmplitude = 0.9;  // of the envelope's range, at first

json identification_json(const ResponseModel& model, const ResponsePlan& plan) {
  const FrequencyResponse& r = model.response;
  json gains = json::array();
  for (const auto& g : r.gain)
    gains.push_back({{"re", matrix_json(g.real())}, {"im", matrix_json(g.imag())}});
  return {{"harmonics_identified", r.identified},
          {"dead_time_s", r.dead_time_s},
          {"time_constant_s", r.time_constant_s},
          {"lag_model_residual", r.lag_model_residual},
          {"drag_ratio", model.fluid.drag_ratio},
          {"residual_rms", r.residual_rms},
          {"field_rms", r.field_rms},
          {"gain", gains},
          {"joules_per_work", model.joules_per_work},
          {"actuator_joules_per_work", model.actuator_joules_per_work},
          {"displacement_scale", model.displacement_scale},
          {"predicted_on_identified", plan.predicted.efficiency},
          {"planner_evaluations", plan.evaluations}};
}

// A round of the model stage: identify the response from every valid trial so far, plan on it
// and run the plan (from the store when resuming). The plan's trial, or nothing when there was
// nothing worth running.
std::optional<StoredTrial> model_round(const ExperimentConfig& cfg, const PlantSetup& host,
                                       const opt::GaitFile& start, TrialStore& store,
                                       TrialRunner& runner,
                                       const std::function<void(const std::string&)>& log) {
  if (const auto stored = runner.stored_command(TrialKind::kModelRefit))
    return runner.run(
        TrialKind::kModelRefit, *stored,
        {{"identified", runner.stored_details().value("identified", json::object())}});
  std::vector<StoredTrial> so_far = store.trials();
  so_far.resize(std::min(so_far.size(), static_cast<std::size_t>(runner.next())));
  std::string why;
  const auto model = identified_model(cfg, host, gather_evidence(so_far, host, start.fluid),
                                      start.fluid, runner.floor(), why);
  if (!model) {
    log(why);
    return std::nullopt;
  }
  const Eigen::MatrixXd best =
      sent_setpoints(host, runner.best_index() >= 0 ? runner.best_command() : start);
  const ResponsePlan plan =
      plan_on_response(*model, {best, sent_setpoints(host, start)}, runner.sign());
  auto floored = [&](const ResponsePrediction& q) {
    return floored_efficiency(q.efficiency, q.displacement, model->min_displacement);
  };
  const double best_predicted = floored(predict(*model, best));
  const double plan_predicted = floored(plan.predicted);
  const FrequencyResponse& r = model->response;
  char line[360];
  std::snprintf(line, sizeof line,
                "identified: response residual %.1f %% of the field (a lag-and-dead-time model "
                "misses %.0f %% of it), drag ratio %.3g, measured over modelled displacement "
                "%.3g; planned: predicted %.4f, the best trial so far predicted %.4f",
                100 * r.relative_residual(), 100 * r.lag_model_residual, model->fluid.drag_ratio,
                model->displacement_scale, plan_predicted, best_predicted);
  log(line);
  if (plan.setpoints.size() == 0 ||
      runner.sign() * plan_predicted <= 1.01 * runner.sign() * best_predicted) {
    log("the model expects no gain over the best trial: measured steps next");
    return std::nullopt;
  }
  return runner.run(TrialKind::kModelRefit, setpoint_gait(host, plan.setpoints, 40, start.fluid),
                    {{"identified", identification_json(*model, plan)}});
}

// Identification trial t (of one per actuator) at `amplitude` of the envelope's range, within
// its slew (0.05 per 5 ms tick).
opt::GaitFile identification_command(const ExperimentConfig& cfg, const PlantSetup& host,
                                     const opt::GaitFile& start, int t, double amplitude) {
  const int m = static_cast<int>(host.plant.actuator_shapes.size());
  return setpoint_gait(
      host,
      response_identification_setpoints(m, t, kIdentifiedHarmonics, kSetpointSamples, amplitude,
                                        8.0, cfg.period_s),
      40, start.fluid);
}

// A fast swimmer crosses a small tank within one identification trial at full amplitude (at high
// Re, 0.4 m a cycle): a trial that reached a wall is run once more at half of it, as the fit
// takes trials of any scale. Only once: a body that still reaches the wall leaves that trial out.
// The amplitude to run it again at after one at `amplitude`, or none.
std::optional<double> retry_amplitude(double amplitude, bool valid, const std::string& reason) {
  if (valid || !reached_wall(reason) || amplitude < kIdentifyAmplitude) return std::nullopt;
  return 0.5 * amplitude;
}

// Identification trials (every actuator on harmonics 1..3 with orthogonal phases), then model
// rounds; ended when the model fits poorly, expects no gain over the best trial, or its last
// plan measured a lower efficiency than the best trial before it (the model misranks what it
// plans: more rounds on it would spend the trials that measured steps need). That compares the
// measured efficiencies, not the floored ones: a plan that gained but fell short of the floor is
// the model's displacement scale missing, which the next round fits.
void model_stage(const ExperimentConfig& cfg, const PlantSetup& host, const opt::GaitFile& start,
                 TrialStore& store, TrialRunner& runner,
                 const std::function<void(const std::string&)>& log) {
  const int m = static_cast<int>(host.plant.actuator_shapes.size());
  for (int t = 0; t < m && !runner.stopped(); ++t)
    for (std::optional<double> a = kIdentifyAmplitude; a;) {
      const StoredTrial r =
          runner.run(TrialKind::kIdentify, identification_command(cfg, host, start, t, *a),
                     {{"identification", {{"trial", t + 1}, {"of", m}, {"amplitude", *a}}}});
      a = runner.stopped() || runner.next() >= cfg.trials ? std::nullopt
                                                          : retry_amplitude(*a, r.valid, r.reason);
    }
  for (int round = 0; round < kModelRounds && !runner.stopped() && runner.next() < cfg.trials;
       ++round) {
    const bool had_best = runner.best_index() >= 0;
    const double best_before = runner.best();
    const auto refit = model_round(cfg, host, start, store, runner, log);
    if (!refit) return;
    const bool gained = refit->valid && (!had_best || runner.sign() * refit->efficiency >
                                                          runner.sign() * best_before);
    if (!gained && !runner.stopped()) {
      log("the model's plan measured a lower efficiency than the best trial: measured steps "
          "next");
      return;
    }
  }
}

// The plan a perfect identification would make: the plant's frequency response from
// identification trials in simulated time with the true backbone for a camera, planned on.
// The open-loop setpoints when the response cannot be identified or fits poorly.
Eigen::MatrixXd response_plan_on_truth(const ExperimentConfig& cfg, const PlantSetup& plant,
                                       const PlantSetup& host, const opt::GaitFile& start,
                                       double sign, double floor) {
  const int m = static_cast<int>(host.plant.actuator_shapes.size());
  const Eigen::MatrixXd open = sent_setpoints(host, start);
  ExperimentEvidence e;
  for (int t = 0; t < m; ++t) {
    opt::GaitFile command;
    TrialResult r;
    for (std::optional<double> a = kIdentifyAmplitude; a;
         a = retry_amplitude(*a, r.valid, r.reason)) {
      command = identification_command(cfg, host, start, t, *a);
      const TrialSpec spec =
          trial_spec(command, cfg.period_s, cfg.measure_cycles, cfg.settle_cycles);
      r = run_simulated_trial(plant, spec, start.fluid, {}, SimulatedCamera::Truth,
                              &host.plant.actuator_shapes);
    }
    if (!r.valid) return open;
    e.add(r.measured_field, sent_setpoints(host, command), r.energy_per_cycle, r.displacement,
          start.fluid, r.actuator_energy_per_cycle);
  }
  std::string why;
  const auto model = identified_model(cfg, host, e, start.fluid, floor, why);
  if (!model) return open;
  const ResponsePlan plan = plan_on_response(*model, {open}, sign);
  return plan.setpoints.size() ? plan.setpoints : open;
}

// The grade: the plant simulation's own optimum under the experiment's objective, searched from
// the open-loop setpoints and from the optimum of the plant's kinematic model (its shapes,
// gains, lag and water as the optimiser would see them), and from a plan on the plant's own
// frequency response.
PlantGrade search_plant_optimum(const ExperimentConfig& cfg, const PlantSetup& plant,
                                const PlantSetup& host, const opt::GaitFile& start, double sign,
                                double floor, const PlannerOptions& po) {
  GradeRequest q;
  std::ifstream in(cfg.plant);
  q.plant_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  q.objective = cfg.objective;
  q.period_s = cfg.period_s;
  q.measure_cycles = cfg.measure_cycles;
  q.settle_cycles = cfg.settle_cycles;
  q.model_fluid = start.fluid;
  q.sign = sign;
  q.min_displacement = floor;
  q.host_shapes = host.plant.actuator_shapes;
  const Eigen::MatrixXd open = sent_setpoints(host, start);
  // The kinematic-model optimum's command is in the plant's own shapes: decoded with them.
  q.starts = {open, sent_setpoints(plant, plant_optimum(plant, open, sign, po).command),
              response_plan_on_truth(cfg, plant, host, start, sign, floor)};
  return grade_plant(plant, q, default_cache_dir());
}

}  // namespace

double predicted_efficiency(const opt::GaitFile& command) {
  const opt::SwimmerModel model(command.modes, command.fluid, 60);
  return opt::evaluate(model, command.make_gait()).efficiency;
}

PlantSetup host_view(const ExperimentConfig& cfg, const PlantSetup& plant) {
  PlantSetup host = plant;
  if (!cfg.actuate) return host;
  const ActuateConfig a = read_actuate_config(cfg.actuate->string());
  const std::size_t n = plant.plant.actuators.size();
  if (a.shapes.size() != n)
    throw ConfigError(
        cfg.actuate->string(), "actuators.count",
        std::to_string(n) + ": the robot's status frames carry " + std::to_string(n) + " channels");
  host.plant.actuator_shapes = a.shapes;
  return host;
}

namespace {

// The configuration an experiment runs with: the file's, with the command line's overrides for a
// new one, and the experiment's own copies of its inputs for a resumed one (the experiment that
// was started is the one continued).
ExperimentConfig experiment_inputs(const std::string& config_path, const fs::path& dir, bool resume,
                                   const ExperimentOverrides& overrides) {
  ExperimentConfig cfg = read_experiment_config(config_path);
  if (resume) {
    cfg.plant = dir / "plant.yaml";
    cfg.gait = dir / "open_loop_gait.json";
    if (fs::exists(dir / "actuate.yaml")) cfg.actuate = dir / "actuate.yaml";
    if (cfg.calibration) cfg.calibration = dir / "calibration.yaml";
  } else {
    if (overrides.gait) cfg.gait = *overrides.gait;
    if (overrides.trials) cfg.trials = *overrides.trials;
  }
  return cfg;
}

// A new experiment's directory: its budget, copies of its inputs and the camera calibration the
// trials track with (the lab's, or the plant's lens exactly).
void record_inputs(const std::string& config_path, const fs::path& dir, const ExperimentConfig& cfg,
                   const PlantSetup& plant, const opt::GaitFile& start, TrialStore& store) {
  store.set_meta("trials", std::to_string(cfg.trials));
  fs::copy_file(config_path, dir / "config.yaml", fs::copy_options::overwrite_existing);
  fs::copy_file(cfg.plant, dir / "plant.yaml", fs::copy_options::overwrite_existing);
  if (cfg.actuate)
    fs::copy_file(*cfg.actuate, dir / "actuate.yaml", fs::copy_options::overwrite_existing);
  opt::write_json_file(dir / "open_loop_gait.json", opt::to_json(start));
  const CameraConfig& cam = plant.camera;
  const vision::CameraCalibration cal =
      cfg.calibration ? vision::read_calibration(cfg.calibration->string())
                      : vision::lens_camera(cam.width, cam.height, cam.pixels_per_metre, cam.lens);
  if (cal.image_width != cam.width || cal.image_height != cam.height)
    throw ConfigError(config_path, "calibration",
                      "a calibration of the plant's " + std::to_string(cam.width) + "x" +
                          std::to_string(cam.height) + " camera");
  vision::write_calibration((dir / "calibration.yaml").string(), cal);
  store.set_meta("version", SWIMBENCH_VERSION);
  store.set_meta("config", fs::absolute(config_path).string());
}

// Measured steps around the best trial so far, for the rest of the budget. They scale and shift
// each actuator's setpoints (the best command as the robot receives it), not the model's shape
// variables: a robot's actuators are what the lab can drive one by one, and a gait of the model's
// modes reaches the actuators mixed.
void refine_stage(const ExperimentConfig& cfg, const PlantSetup& host, const opt::FluidModel& fluid,
                  TrialRunner& runner) {
  const int left = cfg.trials - runner.next();
  if (runner.stopped() || left <= 0 || runner.best_index() < 0) return;
  // The best command as asked, not as the envelope clamped it: at the start point the robot
  // gets the same setpoints either way, but a smaller amplitude then takes a smaller wave, not a
  // clamped wave's flat top scaled down (the high-Re plant's serpenoid asks for more than 1).
  const opt::GaitFile around = setpoint_gait(
      host, command_setpoints(host, runner.best_command(), kSetpointSamples), 40, fluid);
  // The known start's measured numbers: its score for the searches that are floored, its
  // efficiency and displacement for the one that keeps the floor as a constraint.
  const bool constrained = cfg.refiner == Refiner::kCobyla;
  const RefineStep known{true, constrained ? runner.best() : runner.best_score(), 0.0,
                         runner.best_displacement()};
  const std::vector<int>& harmonics = cfg.refine_harmonics;
  const auto step = [&](const std::vector<double>& p) {
    const StoredTrial t =
        runner.run(TrialKind::kRefine, gait_at(around, p, harmonics), {{"subspace", p}});
    if (runner.stopped()) throw RefineStop{};
    if (!t.valid) return RefineStep{false, 0.0, 0.0};
    const double v = constrained ? t.efficiency : runner.score(t);
    return RefineStep{true, v, relative_spread(t) * std::abs(v), t.displacement};
  };
  if (cfg.refiner == Refiner::kBayes)
    refine_gait_bayes(around, left, step, &known, harmonics);
  else if (constrained)
    refine_gait_constrained(around, left, step, runner.floor(), &known, harmonics);
  else
    refine_gait(around, left, step, &known, harmonics);
}

// The grading trial: the plant's own optimum (searched, or from the store when resuming), run as
// a trial like the others. Its score, or nothing when it is not graded or not valid.
std::optional<double> grade_stage(const ExperimentConfig& cfg, const fs::path& dir,
                                  const PlantSetup& plant, const PlantSetup& host,
                                  const opt::GaitFile& start, TrialRunner& runner) {
  if (runner.stopped() || !cfg.grade) return std::nullopt;
  opt::GaitFile grade_command;
  json grade_details;
  if (const auto stored = runner.stored_command(TrialKind::kPlantOptimum)) {
    grade_command = *stored;
    grade_details = {
        {"predicted_on_truth", runner.stored_details().value("predicted_on_truth", 0.0)}};
  } else {
    PlannerOptions po;
    po.period_s = cfg.period_s;
    const PlantGrade g =
        search_plant_optimum(cfg, plant, host, start, runner.sign(), runner.floor(), po);
    grade_command = g.command;
    grade_details = {{"grade_search",
                      {{"objective", describe(cfg.objective)},
                       {"efficiency_on_truth", g.efficiency},
                       {"simulated_trials", g.evaluations},
                       {"cached", g.cached}}}};
  }
  opt::write_json_file(dir / "plant_optimum_gait.json", opt::to_json(grade_command));
  const StoredTrial g = runner.run(TrialKind::kPlantOptimum, grade_command, grade_details, false);
  return g.valid ? std::optional<double>(runner.score(g)) : std::nullopt;
}

// What the store says of the experiment: counts, the best trial by the one rule (BestTrial),
// when the targets were first reached, and whether the grade held.
ExperimentSummary summarise(const std::vector<StoredTrial>& all, const TrialRunner& runner,
                            std::optional<double> plant_best, double& best_measured) {
  ExperimentSummary s;
  s.stopped = runner.stopped();
  s.stop_reason = runner.stop_reason();
  s.rig_lost = runner.rig_lost();
  BestTrial ranking;
  for (const auto& t : all) {
    if (t.kind == TrialKind::kPlantOptimum) continue;
    ++s.trials;
    if (!t.valid) continue;
    ++s.valid_trials;
    if (t.kind == TrialKind::kOpenLoop) s.open_loop_efficiency = runner.score(t);
    if (ranking.offer(t.efficiency, runner.score(t))) {
      best_measured = t.efficiency;
      s.best_trial = t.index + 1;
    }
    // Counted on the floored efficiency: a stroke below the floor reaches no target.
    const double best_score = ranking.score();
    const bool near_optimum = plant_best && best_score / *plant_best >= kTargetOfPlantOptimum;
    if (s.trials_to_95_percent < 0 && near_optimum) s.trials_to_95_percent = s.trials;
    if (s.trials_to_target < 0 && s.open_loop_efficiency && near_optimum &&
        best_score / *s.open_loop_efficiency >= kTargetOverOpenLoop)
      s.trials_to_target = s.trials;
  }
  // The summary's efficiencies are floored (floored_efficiency): the measured ones for every trial
  // that swam at least the floor; the store keeps each trial's measured one.
  if (ranking.have()) s.best_efficiency = ranking.score();
  s.plant_optimum_efficiency = plant_best;
  if (plant_best && ranking.have()) {
    // The loop may come out above the optimum only by what the two measurements can scatter.
    double se_best = 0, se_grade = 0;
    for (const auto& t : all) {
      if (t.kind == TrialKind::kPlantOptimum) se_grade = relative_spread(t);
      if (t.index + 1 == s.best_trial) se_best = relative_spread(t);
    }
    s.grade_tolerance = 2 * std::sqrt(se_best * se_best + se_grade * se_grade);
    s.grade_failed = ranking.score() / *plant_best > 1 + *s.grade_tolerance;
  }
  return s;
}

void write_summary(const fs::path& dir, const ExperimentConfig& cfg, const ExperimentSummary& s,
                   double floor, std::optional<double> best_measured) {
  auto opt_num = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json summary = {{"objective", describe(cfg.objective)},
                  {"min_displacement", floor},
                  {"open_loop_efficiency", opt_num(s.open_loop_efficiency)},
                  {"best_efficiency", opt_num(s.best_efficiency)},
                  {"best_measured_efficiency", opt_num(best_measured)},
                  {"best_trial", s.best_trial},
                  {"trials", s.trials},
                  {"valid_trials", s.valid_trials},
                  {"best_gait", fs::absolute(dir / "best_gait.json").string()},
                  {"plant_optimum_efficiency", opt_num(s.plant_optimum_efficiency)},
                  {"trials_to_target", s.trials_to_target},
                  {"trials_to_95_percent_of_plant_optimum", s.trials_to_95_percent},
                  {"stopped", s.stopped},
                  {"stop_reason", s.stop_reason},
                  {"rig_lost", s.rig_lost}};
  if (s.open_loop_efficiency && s.best_efficiency)
    summary["improvement_over_open_loop"] = *s.best_efficiency / *s.open_loop_efficiency;
  if (s.plant_optimum_efficiency && s.best_efficiency) {
    summary["fraction_of_plant_optimum"] = *s.best_efficiency / *s.plant_optimum_efficiency;
    summary["grade"] = {{"tolerance", *s.grade_tolerance},
                        {"passed", !s.grade_failed},
                        {"why", s.grade_failed ? "the loop beat the plant's optimum by more than "
                                                 "the measurements' spread: the grade is wrong"
                                               : "the loop's best is within the plant's optimum"}};
  }
  opt::write_json_file(dir / "summary.json", summary);
}

}  // namespace

ExperimentSummary run_experiment(const std::string& config_path, const fs::path& dir, bool resume,
                                 const ExperimentHooks& hooks,
                                 const ExperimentOverrides& overrides) {
  ExperimentConfig cfg = experiment_inputs(config_path, dir, resume, overrides);
  const fs::path store_path = dir / "trials.sqlite";
  if (resume && !fs::exists(dir)) throw ExperimentError("nothing to resume in " + dir.string());
  const ExperimentLock lock(dir);  // before anything else of it is read: one commander at a time
  const bool stored = TrialStore::exists(store_path.string());
  if (!resume && stored)
    throw ExperimentError(dir.string() + " already holds an experiment; --resume continues it");
  if (resume && !stored) throw ExperimentError("nothing to resume in " + dir.string());
  const PlantSetup plant = read_plant_config(cfg.plant.string());
  const PlantSetup host = host_view(cfg, plant);  // what the lab believes of the robot
  const opt::GaitFile start = opt::read_gait_file(cfg.gait);
  if (cfg.objective == Objective::Energy && !hooks.run_trial &&
      plant.plant.body_model != BodyModel::Elastic)
    throw ConfigError(config_path, "objective",
                      "geometric: this plant's board reports no actuator power (body.model "
                      "kinematic); the energy objective needs body.model elastic");
  TrialStore store(store_path.string());
  if (!resume)
    record_inputs(config_path, dir, cfg, plant, start, store);
  else if (const auto t = store.meta("trials"))
    cfg.trials = std::stoi(*t);
  auto log = [&](const std::string& s) {
    if (hooks.log) hooks.log(s);
  };
  std::optional<vision::CameraCalibration> tracking;
  if (cfg.calibration) tracking = vision::read_calibration((dir / "calibration.yaml").string());
  TrialRunner runner(cfg, plant, host.plant.actuator_shapes, start.fluid, store, hooks, tracking);
  const int m = static_cast<int>(plant.plant.actuator_shapes.size());

  runner.run(TrialKind::kOpenLoop, start, json::object());
  if (!runner.stopped() && cfg.identify && cfg.trials >= m + 2)
    model_stage(cfg, host, start, store, runner, log);
  refine_stage(cfg, host, start.fluid, runner);
  const std::optional<double> plant_best = grade_stage(cfg, dir, plant, host, start, runner);

  double best_measured = 0.0;
  const ExperimentSummary s = summarise(store.trials(), runner, plant_best, best_measured);
  if (runner.best_index() >= 0)
    opt::write_json_file(dir / "best_gait.json", opt::to_json(runner.best_command()));
  write_summary(dir, cfg, s, runner.floor(),
                s.best_efficiency ? std::optional<double>(best_measured) : std::nullopt);
  return s;
}

}  // namespace swimbench::bench
