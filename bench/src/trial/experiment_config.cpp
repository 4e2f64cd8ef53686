#include "swimbench/bench/trial/experiment_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "../plant/yaml_reader.hpp"
#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::bench {

namespace fs = std::filesystem;

namespace {

// A name the system cannot even look up (too long, a loop of links) is no existing file either.
bool is_there(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec) && !ec;
}

// `refine_harmonics`: a list of distinct whole harmonic orders, 2 to 9.
std::vector<int> read_harmonics(const YamlReader& r, const YAML::Node& n) {
  const char* want = "a list of distinct harmonic orders, whole numbers 2 to 9 (e.g. [3])";
  std::vector<int> out;
  if (!n) return out;
  if (!n.IsSequence()) throw ConfigError(r.file, "refine_harmonics", want);
  for (const auto& x : n) {
    const double v = r.number(x, "refine_harmonics", 0, 2, 9);
    const int h = static_cast<int>(v);
    if (static_cast<double>(h) != v || std::find(out.begin(), out.end(), h) != out.end())
      throw ConfigError(r.file, "refine_harmonics", want);
    out.push_back(h);
  }
  return out;
}

}  // namespace

const char* describe(Objective o) {
  return o == Objective::Energy ? "energy" : "geometric";
}

const char* describe(Refiner r) {
  switch (r) {
    case Refiner::kBayes:
      return "bayes";
    case Refiner::kCobyla:
      return "cobyla";
    case Refiner::kBobyqa:
      return "bobyqa";
  }
  return "bobyqa";
}

ExperimentConfig read_experiment_config(const std::string& path, const fs::path& copies) {
  const YamlReader r{path};
  const YAML::Node root = r.load();
  r.only(root, "",
         {"plant", "gait", "actuate", "period_s", "trials", "measure_cycles", "settle_cycles",
          "identify", "grade", "objective", "calibration", "min_displacement", "refiner",
          "refine_harmonics"});
  ExperimentConfig c;
  c.objective =
      r.text(root["objective"], "objective", "geometric", {"geometric", "energy"}) == "energy"
          ? Objective::Energy
          : Objective::Geometric;
  const fs::path here = fs::path(path).parent_path();
  // A stored experiment's file names are the original folder's; its copies are what it ran with.
  auto file = [&](const char* key, const char* copy) {
    return copies.empty() ? here / root[key].as<std::string>() : copies / copy;
  };
  for (const char* key : {"plant", "gait"}) {
    if (!root[key] || !root[key].IsScalar())
      throw ConfigError(path, key, "a file name (relative to this file)");
    const fs::path p =
        file(key, std::string(key) == "plant" ? "plant.yaml" : "open_loop_gait.json");
    if (!is_there(p)) throw ConfigError(path, key, "an existing file (" + p.string() + ")");
    (std::string(key) == "plant" ? c.plant : c.gait) = p;
  }
  // The lab's model of the robot comes from the actuate node's configuration, never from the
  // plant's file (a tank has no plant file to read it from).
  if (!root["actuate"] || !root["actuate"].IsScalar())
    throw ConfigError(path, "actuate",
                      "a file name (relative to this file): the actuate node's configuration, "
                      "the lab's model of the robot (actuator count, shapes, amplitude)");
  const fs::path act = file("actuate", "actuate.yaml");
  if (!is_there(act)) throw ConfigError(path, "actuate", "an existing file (" + act.string() + ")");
  c.actuate = act;
  if (root["calibration"]) {
    const fs::path cal = copies.empty() ? here / root["calibration"].as<std::string>("")
                                        : copies / "calibration.yaml";
    try {
      vision::read_calibration(cal.string());
    } catch (const std::exception& e) {
      throw ConfigError(path, "calibration",
                        "a readable camera calibration file (" + std::string(e.what()) + ")");
    }
    c.calibration = cal;
  }
  c.period_s = r.number(root["period_s"], "period_s", 1.0, 0.1, 60);
  c.trials = static_cast<int>(r.number(root["trials"], "trials", 20, 1, 1000));
  c.measure_cycles = static_cast<int>(r.number(root["measure_cycles"], "measure_cycles", 3, 1, 50));
  c.settle_cycles = static_cast<int>(r.number(root["settle_cycles"], "settle_cycles", 1, 0, 50));
  // By the closed-loop table (README): under `energy` the Gaussian process meets one target
  // more than BOBYQA; under `geometric` the two are level and BOBYQA stays.
  const Refiner by_table = c.objective == Objective::Energy ? Refiner::kBayes : Refiner::kBobyqa;
  const std::string refiner =
      r.text(root["refiner"], "refiner", describe(by_table),
             {describe(Refiner::kBobyqa), describe(Refiner::kBayes), describe(Refiner::kCobyla)});
  for (Refiner k : {Refiner::kBobyqa, Refiner::kBayes, Refiner::kCobyla})
    if (refiner == describe(k)) c.refiner = k;
  c.refine_harmonics = read_harmonics(r, root["refine_harmonics"]);
  if (root["min_displacement"])
    c.min_displacement = r.number(root["min_displacement"], "min_displacement", 0.0, 0.0, 1.0);
  for (const char* key : {"identify", "grade"}) {
    const YAML::Node n = root[key];
    bool v = true;
    if (n) {
      if (!n.IsScalar() || (n.as<std::string>() != "true" && n.as<std::string>() != "false"))
        throw ConfigError(path, key, "true or false");
      v = n.as<std::string>() == "true";
    }
    (std::string(key) == "identify" ? c.identify : c.grade) = v;
  }
  return c;
}

}  // namespace swimbench::bench
