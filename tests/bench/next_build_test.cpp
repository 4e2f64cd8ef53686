// The next build's design against the simulated elastic plant, which is not the design's beam:
// the beam fitted to one robot's trials must predict the response of actuators that robot does
// not have (measured on a second robot of the same body), and the design must keep its rules
// and write files the rest of swimbench reads. Bad requests exit 2 naming what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "swimbench/bench/plant/actuate_config.hpp"
#include "swimbench/bench/trial/command_planner.hpp"
#include "swimbench/bench/trial/experiment.hpp"
#include "swimbench/bench/trial/experiment_identification.hpp"
#include "swimbench/bench/trial/next_build_files.hpp"
#include "temp_dir.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;

const std::string kExamples = SWIMBENCH_EXAMPLES_DIR;

// An experiment of `trials` on `plant` with the lab's `actuate`, in dir/name.
fs::path run_on(const fs::path& dir, const std::string& name, const fs::path& plant,
                const fs::path& actuate, int trials) {
  const fs::path cfg = dir / (name + ".yaml");
  std::ofstream(cfg) << "plant: " << plant.string() << "\nactuate: " << actuate.string()
                     << "\ngait: " << kExamples << "/two_mode_low_re.json\n"
                     << "period_s: 1.0\ntrials: " << trials
                     << "\nmeasure_cycles: 3\nidentify: true\ngrade: false\n";
  run_experiment(cfg.string(), dir / name, false);
  return dir / name;
}

// The tapered plant (and its lab model) with other actuators: three of `profile` and of its own
// gains' mean, apart, where the built robot's overlap and reach past its ends.
std::pair<fs::path, fs::path> other_actuators(const fs::path& dir, const std::string& profile) {
  YAML::Node plant = YAML::LoadFile(kExamples + "/elastic-tapered.yaml");
  YAML::Node lab = YAML::LoadFile(kExamples + "/elastic-tapered-actuate.yaml");
  YAML::Node f = YAML::Load("[[0.0, 0.3], [0.36, 0.64], [0.7, 1.0]]");
  for (YAML::Node a : {plant["actuators"], lab["actuators"]}) {
    a["footprints"] = f;
    a["profile"] = profile;
  }
  plant["actuators"]["gain"] = (1.1 + 0.95 + 0.9) / 3;
  const fs::path p = dir / (profile + "-plant.yaml"), l = dir / (profile + "-actuate.yaml");
  std::ofstream(p) << plant;
  std::ofstream(l) << lab;
  return {p, l};
}

ResponseModel identified(const fs::path& experiment) {
  const StoredExperiment e = read_stored_experiment(experiment);
  std::string why;
  const auto m = identified_model(e, why);
  if (!m) throw std::runtime_error(why);
  return *m;
}

// Over the body but its last tenth at each end, where the tracker extrapolates the curvature.
double relative(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  const Eigen::Index skip =
      static_cast<Eigen::Index>(std::ceil(0.1 * static_cast<double>(b.rows() - 1) - 1e-9));
  const Eigen::Index n = b.rows() - 2 * skip;
  return (a.middleRows(skip, n) - b.middleRows(skip, n)).norm() / b.middleRows(skip, n).norm();
}

class NextBuild : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir("next-build");
    built_ = run_on(tmp_->path, "built", kExamples + "/elastic-tapered.yaml",
                    kExamples + "/elastic-tapered-actuate.yaml", 8);
  }
  static void TearDownTestSuite() { delete tmp_; }
  static TempDir* tmp_;
  static fs::path built_;
};
TempDir* NextBuild::tmp_ = nullptr;
fs::path NextBuild::built_;

TEST_F(NextBuild, TheBeamFittedToOneRobotPredictsActuatorsItDoesNotHave) {
  const ResponseModel a = identified(built_);
  const Eigen::MatrixXd built =
      footprint_matrix(read_stored_experiment(built_).host.plant.actuator_shapes, 201);
  const BodyResponseFit fit = fit_body_response(a.response, built);
  EXPECT_LT(fit.relative_residual, 0.15);
  // The tapered body's sperm number at 1 Hz lies between 5 and 8 (its file's comment).
  EXPECT_GT(fit.params.sperm_number(2 * M_PI), 4.0);
  EXPECT_LT(fit.params.sperm_number(2 * M_PI), 9.0);

  double gain = 0.0;
  for (double g : fit.params.gains) gain += g / static_cast<double>(fit.params.gains.size());
  // The rigid guess: the body takes the actuators' preferred curvature, lagged.
  BodyResponseParameters rigid = fit.params;
  rigid.stiffness = {1e6, 1e6, 1e6};
  // A flat top's ramps are sharper than the tracker resolves: it predicts less well.
  for (const auto& [profile, most] : {std::pair{"cosine", 0.15}, std::pair{"flat", 0.3}}) {
    const auto [plant, lab] = other_actuators(tmp_->path, profile);
    const fs::path other = run_on(tmp_->path, profile, plant, lab, 5);
    const ResponseModel b = identified(other);
    const Eigen::MatrixXd fine =
        footprint_matrix(read_stored_experiment(other).host.plant.actuator_shapes, 201);
    const FrequencyResponse predicted = predicted_response(fit.params, fine, gain, b.response);
    const FrequencyResponse naive = predicted_response(rigid, fine, gain, b.response);
    const double miss = relative(predicted.gain[0], b.response.gain[0]);
    const double naive_miss = relative(naive.gain[0], b.response.gain[0]);
    std::cerr << profile << ": beam fit " << fit.relative_residual << ", prediction misses " << miss
              << " of the other robot's response (the rigid guess " << naive_miss << ")\n";
    EXPECT_LT(miss, most) << profile;
    EXPECT_LT(miss, 0.5 * naive_miss) << profile;
  }
}

TEST_F(NextBuild, TheProposalKeepsItsRulesAndItsFilesRead) {
  const fs::path out = tmp_->path / "next";
  NextBuildRequest q;
  q.actuators = 4;
  q.footprint_min = 0.18;
  const NextBuildReport r = design_from_experiment(built_, q, out);
  ASSERT_EQ(r.design.footprints.size(), 4u);
  double last_end = 0.0;
  for (const auto& [a, b] : r.design.footprints) {
    EXPECT_GE(a, last_end);
    EXPECT_GE(b - a, 0.18 - 1e-9);
    EXPECT_LE(b, 1.0);
    last_end = b;
  }
  EXPECT_FALSE(r.design.self_contact);
  EXPECT_LE(r.design.setpoints.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_TRUE(std::isfinite(r.design.efficiency_spread));
  EXPECT_GT(r.design.efficiency_spread, 0.0);
  // The beam's prediction of the built robot against what its trials measured (the model
  // overestimates a little: the tracker sees a smoother body than the rod).
  ASSERT_TRUE(r.measured_best);
  EXPECT_NEAR(r.design.original.efficiency / *r.measured_best, 1.0, 0.3);

  const PlantSetup plant = read_plant_config((out / "plant.yaml").string());
  ASSERT_EQ(plant.plant.actuators.size(), 4u);
  const ActuateConfig lab = read_actuate_config((out / "actuate.yaml").string());
  ASSERT_EQ(lab.shapes.size(), 4u);
  const ExperimentConfig next = read_experiment_config((out / "experiment.yaml").string());
  EXPECT_EQ(next.trials, 20);
  // The proposed gait, as the actuator map makes it, is the planned setpoints.
  PlantSetup host = plant;
  host.plant.actuator_shapes = lab.shapes;
  const Eigen::MatrixXd u =
      command_setpoints(host, optimizer::read_gait_file(out / "gait.json"), 200);
  EXPECT_LT((u.row(0) - r.design.setpoints.row(0)).cwiseAbs().maxCoeff(), 1e-6);
  const nlohmann::json d = nlohmann::json::parse(std::ifstream(out / "design.json"));
  EXPECT_EQ(d["actuators"], 4);
  EXPECT_GT(d["predicted"]["efficiency"].get<double>(), 0.0);

  // The lab's check: the proposed robot built as a simulated plant, its gait run as the first
  // trial of its experiment, measures what the design predicted (the beam overestimates a little).
  ExperimentOverrides one;
  one.trials = 1;
  const ExperimentSummary proposed =
      run_experiment((out / "experiment.yaml").string(), tmp_->path / "proposed", false, {}, one);
  ASSERT_TRUE(proposed.open_loop_efficiency);
  EXPECT_NEAR(*proposed.open_loop_efficiency / r.design.predicted.efficiency, 1.0, 0.25);
}

TEST_F(NextBuild, BadRequestsExitTwoNamingWhatIsWrong) {
  const std::string dir = built_.string(), out = (tmp_->path / "refused").string();
  auto refused = [&](const std::string& args, const std::string& says) {
    const test::Run r = test::run("design " + args + " --out " + out);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  };
  refused(dir + " --actuators 5 --footprint-min 0.25", "longer than the body");
  refused(dir + " --actuators 2 --footprint-min 0.05", "--footprint-min");
  refused(dir + " --actuators 0", "--actuators 0");
  refused((tmp_->path / "nowhere").string() + " --actuators 2", "holds no experiment");
  // An empty trials.sqlite (what a read-write sqlite3 probe leaves) beside a config is no
  // experiment either, and stays untouched.
  const fs::path probed = tmp_->path / "probed";
  fs::create_directories(probed);
  fs::copy_file(built_ / "config.yaml", probed / "config.yaml");
  std::ofstream(probed / "trials.sqlite").flush();
  refused(probed.string() + " --actuators 2", "holds no experiment");
  EXPECT_EQ(fs::file_size(probed / "trials.sqlite"), 0u);
  // Two trials: the open loop and one identification trial cannot identify three actuators.
  const fs::path few = run_on(tmp_->path, "few", kExamples + "/elastic-tapered.yaml",
                              kExamples + "/elastic-tapered-actuate.yaml", 2);
  refused(few.string() + " --actuators 3", "a design needs at least 4");
}

TEST(NextBuildRules, SelfContactIsABodyFoldedOntoItself) {
  Eigen::MatrixXd straight = Eigen::MatrixXd::Zero(4, 41);
  EXPECT_FALSE(field_self_contact(straight, 0.04));
  // A uniform curvature of 2 pi / L closes the body into a circle: its ends meet.
  EXPECT_TRUE(field_self_contact(Eigen::MatrixXd::Constant(4, 41, 2 * M_PI), 0.04));
  // Half of that is a semicircle, ends a diameter (0.32 L) apart.
  EXPECT_FALSE(field_self_contact(Eigen::MatrixXd::Constant(4, 41, M_PI), 0.04));
}

}  // namespace
}  // namespace swimbench::bench
