#include "swimbench/bench/trial/next_build_files.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "swimbench/bench/trial/command_planner.hpp"
#include "swimbench/bench/trial/experiment_identification.hpp"
#include "swimbench/bench/trial/trial_details.hpp"
#include "swimbench/optimizer/curvature_field.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;
namespace opt = swimbench::optimizer;
using nlohmann::json;
using Footprints = std::vector<std::array<double, 2>>;

YAML::Node footprint_node(const Footprints& f) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& [a, b] : f) {
    YAML::Node pair(YAML::NodeType::Sequence);
    pair.SetStyle(YAML::EmitterStyle::Flow);
    pair.push_back(a);
    pair.push_back(b);
    n.push_back(pair);
  }
  return n;
}

// The mean of a per-actuator list (the new actuators are of the old ones' making).
void average_per_actuator(YAML::Node act, const char* key) {
  if (!act[key] || !act[key].IsSequence() || act[key].size() == 0) return;
  double s = 0.0;
  for (const auto& v : act[key]) s += v.as<double>();
  act[key] = s / static_cast<double>(act[key].size());
}

void write_yaml(const fs::path& path, const YAML::Node& root, const std::string& header) {
  YAML::Emitter e;
  e.SetDoublePrecision(6);
  e << root;
  std::ofstream f(path);
  f << header << e.c_str() << "\n";
  if (!f) throw NextBuildError("could not write " + path.string());
}

void write_robot_files(const StoredExperiment& e, const fs::path& dir, const fs::path& out,
                       const Footprints& f, const std::string& profile) {
  const std::string header =
      "# The next build proposed by `swimbench design` from " + fs::absolute(dir).string() + "\n";
  YAML::Node plant = YAML::LoadFile((dir / "plant.yaml").string());
  YAML::Node act = plant["actuators"];
  act["count"] = static_cast<int>(f.size());
  act["shapes"] = "segments";
  act["footprints"] = footprint_node(f);
  act["profile"] = profile;
  for (const char* key : {"gain", "dead_time", "hysteresis"}) average_per_actuator(act, key);
  write_yaml(out / "plant.yaml", plant, header);
  YAML::Node lab = YAML::LoadFile(e.config.actuate->string());
  lab["actuators"]["count"] = static_cast<int>(f.size());
  lab["actuators"]["shapes"] = "segments";
  lab["actuators"]["footprints"] = footprint_node(f);
  lab["actuators"]["profile"] = profile;
  average_per_actuator(lab["actuators"], "gain");
  write_yaml(out / "actuate.yaml", lab, header);
}

void write_experiment_file(const StoredExperiment& e, const fs::path& dir, const fs::path& out) {
  const ExperimentConfig& c = e.config;
  std::ofstream f(out / "experiment.yaml");
  f << "# The proposed robot's closed loop (swimbench run " << (out / "experiment.yaml").string()
    << " --out DIR)\nplant: plant.yaml\nactuate: actuate.yaml\ngait: gait.json\n";
  if (c.calibration) {
    fs::copy_file(dir / "calibration.yaml", out / "calibration.yaml",
                  fs::copy_options::overwrite_existing);
    f << "calibration: calibration.yaml\n";
  }
  f << "period_s: " << c.period_s << "\ntrials: 20\nmeasure_cycles: " << c.measure_cycles
    << "\nsettle_cycles: " << c.settle_cycles
    << "\nidentify: true\ngrade: " << (c.grade ? "true" : "false")
    << "\nobjective: " << describe(c.objective) << "\n";
  if (c.min_displacement) f << "min_displacement: " << *c.min_displacement << "\n";
  if (!f) throw NextBuildError("could not write " + (out / "experiment.yaml").string());
}

json prediction_json(const ResponsePrediction& p) {
  return {{"displacement", p.displacement}, {"cost", p.cost}, {"efficiency", p.efficiency}};
}

// Both robots' preferred curvature per unit setpoint at 41 points, tail to head (the report's
// drawing), one list per actuator.
json profiles_json(const StoredExperiment& e, const NextBuildDesign& d, const NextBuildRequest& q) {
  auto columns = [](const Eigen::MatrixXd& m) {
    json c = json::array();
    for (Eigen::Index i = 0; i < m.cols(); ++i)
      c.push_back(std::vector<double>(m.col(i).data(), m.col(i).data() + m.rows()));
    return c;
  };
  return {{"built", columns(footprint_matrix(e.host.plant.actuator_shapes, 41))},
          {"proposed",
           columns(footprint_matrix(footprint_bumps(d.footprints, q.amplitude, q.profile), 41))}};
}

json design_json(const NextBuildReport& r, const StoredExperiment& e, const fs::path& dir,
                 const NextBuildRequest& q) {
  const NextBuildDesign& d = r.design;
  const BodyResponseParameters& b = d.body.params;
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  return {{"experiment", fs::absolute(dir).string()},
          {"objective", r.objective},
          {"actuators", d.footprints.size()},
          {"constraints",
           {{"footprint_min", q.footprint_min},
            {"overlap", false},
            {"profile", q.profile == FootprintProfile::kFlat ? "flat" : "cosine"},
            {"setpoint_limit", q.limit},
            {"self_contact", "none of the planned stroke's phases (clearance two half widths)"}}},
          {"footprints", d.footprints},
          {"predicted", prediction_json(d.predicted)},
          {"predicted_efficiency_spread", num(d.efficiency_spread)},
          {"jackknife_fits", d.jackknife_fits},
          {"self_contact", d.self_contact},
          {"built_robot_on_the_body_model", prediction_json(d.original)},
          {"built_robot_measured_best", r.measured_best ? json(*r.measured_best) : json(nullptr)},
          {"built_robot_best_trial_predicted", d.best_trial_predicted},
          {"evidence_trials", r.evidence_trials},
          {"body_model",
           {{"relative_residual", d.body.relative_residual},
            {"stiffness_over_drag", b.stiffness},
            {"sperm_number", b.sperm_number(2 * M_PI / e.config.period_s)},
            {"damping_time_s", b.damping_time},
            {"inertia_time_s", b.inertia_time},
            {"dead_time_s", b.dead_time},
            {"time_constant_s", b.time_constant},
            {"gains", b.gains},
            {"new_actuator_gain", d.gain},
            {"joules_per_work", d.joules_per_work}}},
          {"profiles", profiles_json(e, d, q)},
          {"setpoints", matrix_json(d.setpoints)},
          {"planner_evaluations", d.evaluations}};
}

opt::GaitFile trial_command(const StoredTrial& t) {
  const json d = json::parse(t.details, nullptr, false);
  if (d.is_discarded() || !d.contains("command"))
    throw NextBuildError("trial " + std::to_string(t.index) + " keeps no command in its details");
  return opt::parse_gait_json(d["command"], "trial command");
}

}  // namespace

NextBuildReport design_from_experiment(const fs::path& dir, const NextBuildRequest& request,
                                       const fs::path& out) {
  NextBuildRequest q = request;
  check_next_build_request(q);
  const StoredExperiment e = read_stored_experiment(dir);
  std::vector<StoredTrial> evidence;
  for (const auto& t : e.trials)
    if (t.valid && t.kind != TrialKind::kPlantOptimum) evidence.push_back(t);
  const int m = static_cast<int>(e.host.plant.actuator_shapes.size());
  const ExperimentEvidence all = gather_evidence(evidence, e.host, e.start.fluid);
  const int n = static_cast<int>(all.actuators.size());
  if (n < m + 1)
    throw NextBuildError(
        dir.string() + " has " + std::to_string(n) +
        " valid trials with a measured field; a design needs at least " + std::to_string(m + 1) +
        " (run it with identify: true and trials >= " + std::to_string(m + 2) + ")");
  std::string why;
  const auto model = identified_model(e.config, e.host, all, e.start.fluid, e.floor, why);
  if (!model) throw NextBuildError("the experiment's identification does not hold: " + why);
  fs::create_directories(out);  // before the design's seconds: a place to write it
  const YAML::Node lab = YAML::LoadFile(e.config.actuate->string());
  q.amplitude = lab["actuators"] && lab["actuators"]["amplitude"]
                    ? lab["actuators"]["amplitude"].as<double>()
                    : 6.5;
  q.half_width = e.plant.max_half_width / e.plant.plant.body_length;
  const LeaveOneOut leave_one_out = [&](int i) -> std::optional<ResponseModel> {
    std::vector<StoredTrial> rest = evidence;
    rest.erase(rest.begin() + i);
    std::string ignored;
    return identified_model(e.config, e.host, gather_evidence(rest, e.host, e.start.fluid),
                            e.start.fluid, e.floor, ignored);
  };
  BuiltRobot built;
  built.identified = *model;
  built.shapes = e.host.plant.actuator_shapes;
  built.sign = e.sign;
  built.leave_one_out = leave_one_out;
  built.trials = static_cast<int>(evidence.size());
  const StoredTrial& best = e.trials[static_cast<std::size_t>(e.best_trial)];
  built.best_setpoints = sent_setpoints(e.host, trial_command(best));
  built.best_measured = *e.best_efficiency;
  built.seed_field = opt::curvature_field(e.start, model->response.points(), 200);
  for (std::size_t t = 0; t < all.actuators.size(); ++t)
    built.energies.emplace_back(all.actuators[t].setpoints, all.energies[t]);
  NextBuildReport r;
  r.design = design_next_build(built, q);
  r.out = out;
  r.evidence_trials = n;
  r.measured_best = e.best_efficiency;
  r.objective = describe(e.config.objective);
  r.period_s = e.config.period_s;
  write_robot_files(e, dir, out, r.design.footprints,
                    q.profile == FootprintProfile::kFlat ? "flat" : "cosine");
  PlantSetup next = e.host;
  next.plant.actuator_shapes = footprint_bumps(r.design.footprints, q.amplitude, q.profile);
  opt::write_json_file(out / "gait.json",
                       opt::to_json(setpoint_gait(next, r.design.setpoints, 40, e.start.fluid)));
  write_experiment_file(e, dir, out);
  opt::write_json_file(out / "design.json", design_json(r, e, dir, q));
  return r;
}

}  // namespace swimbench::bench
