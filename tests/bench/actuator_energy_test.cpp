// Each actuator's energy scale against the elastic plant. The plant's actuator i bends the body
// with a moment of stiffness x shape x its state, and its state is its gain times the setpoint
// (behind a lag); the model's work of actuator i is the lagged setpoint times the bending it does
// over the lab's footprint. On a body of one stiffness, the joules per modelled work of actuator
// i is its gain times a factor of where it sits (how well the model's lag, fitted to the bending
// and so including the body's own delay, places its state against its bending). The actuators
// at the two ends of a uniform body sit alike, so their scales' ratio is their gains' ratio.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "swimbench/bench/trial/experiment.hpp"
#include "swimbench/bench/trial/experiment_identification.hpp"
#include "temp_dir.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;

const std::string kExamples = SWIMBENCH_EXAMPLES_DIR;

// Three segment actuators (tail, middle, head) on a body of one stiffness with the gains given,
// no dead band or backlash (they are not a gain); the open loop and the identification trials
// run, and the model identified from them.
ResponseModel identified_with_gains(const fs::path& dir, const std::string& gains) {
  YAML::Node plant = YAML::LoadFile(kExamples + "/elastic-tapered.yaml");
  plant["body"]["stiffness"] = 0.0133;
  plant["body"]["damping"] = 2.1e-4;
  plant["actuators"]["gain"] = YAML::Load(gains);
  plant["actuators"]["dead_band"] = 0.0;
  plant["actuators"]["hysteresis"] = 0.0;
  const fs::path p = dir / "plant.yaml", cfg = dir / "experiment.yaml";
  std::ofstream(p) << plant;
  std::ofstream(cfg) << "plant: " << p.string() << "\nactuate: " << kExamples
                     << "/elastic-tapered-actuate.yaml\ngait: " << kExamples
                     << "/two_mode_low_re.json\nperiod_s: 1.0\ntrials: 5\nmeasure_cycles: 2\n"
                     << "identify: true\ngrade: false\nobjective: energy\n";
  run_experiment(cfg.string(), dir / "run", false);
  const StoredExperiment e = read_stored_experiment(dir / "run");
  std::string why;
  const auto m = identified_model(e, why);
  if (!m) throw std::runtime_error(why);
  return *m;
}

TEST(ActuatorEnergy, EachActuatorsScaleFollowsItsOwnGain) {
  TempDir d("actuator-energy");
  const ResponseModel m = identified_with_gains(d.path, "[1.3, 1.0, 0.65]");
  ASSERT_EQ(m.actuator_joules_per_work.size(), 3u);
  EXPECT_NEAR(m.actuator_joules_per_work[0] / m.actuator_joules_per_work[2], 2.0, 0.1);
  // The common scale lies between the two ends', so it mispredicts both.
  EXPECT_LT(m.joules_per_work, m.actuator_joules_per_work[0]);
  EXPECT_GT(m.joules_per_work, m.actuator_joules_per_work[2]);
}

TEST(ActuatorEnergy, EqualGainsGiveEqualScales) {
  TempDir d("actuator-energy");
  const ResponseModel m = identified_with_gains(d.path, "[1.0, 1.0, 1.0]");
  ASSERT_EQ(m.actuator_joules_per_work.size(), 3u);
  EXPECT_NEAR(m.actuator_joules_per_work[0] / m.actuator_joules_per_work[2], 1.0, 0.1);
}

// Evidence without each actuator's energy (a store from before it was kept, or a board that
// reports only the total): no scale per actuator, the common one for all.
TEST(ActuatorEnergy, WithoutEachActuatorsEnergyTheCommonScaleServesAll) {
  TempDir d("actuator-energy");
  identified_with_gains(d.path, "[1.3, 1.0, 0.65]");
  const StoredExperiment e = read_stored_experiment(d.path / "run");
  ExperimentEvidence all = gather_evidence(e.trials, e.host, e.start.fluid);
  ASSERT_GE(all.actuator_energies.size(), 4u);
  for (auto& a : all.actuator_energies) a.clear();
  std::string why;
  const auto m = identified_model(e.config, e.host, all, e.start.fluid, e.floor, why);
  ASSERT_TRUE(m) << why;
  EXPECT_TRUE(m->actuator_joules_per_work.empty());
  EXPECT_GT(m->joules_per_work, 0.0);
}

}  // namespace
}  // namespace swimbench::bench
