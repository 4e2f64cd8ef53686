#include "swimbench/bench/plant/plant_config.hpp"

#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

#include "camera_config.hpp"
#include "yaml_reader.hpp"

namespace swimbench::bench {
namespace {

// Natural-spline control points of a raised-cosine bump over [centre - width, centre + width].
optimizer::ShapeMode bump(double centre, double width, double amplitude) {
  std::vector<double> p;
  for (int j = 0; j < 10; ++j) {
    const double s = j / 9.0, u = (s - centre) / width;
    p.push_back(std::abs(u) < 1 ? amplitude * 0.5 * (1 + std::cos(M_PI * u)) : 0.0);
  }
  return optimizer::ShapeMode::spline(p);
}

}  // namespace

namespace {

// The rules that tie keys together: an actuator's dead time must be shorter than the board's
// command timeout (else a command could never act before the watchdog vents), and the elastic
// step must satisfy the midpoint rule's limit (docs/physics.md).
void check_timing(const YamlReader& r, const PlantSetup& s) {
  const double watchdog = s.plant.controller.watchdog_timeout_us * 1e-6;
  for (std::size_t i = 0; i < s.plant.actuators.size(); ++i) {
    if (s.plant.actuators[i].dead_time >= watchdog)
      throw ConfigError(r.file, "actuators.dead_time",
                        "less than controller.watchdog_ms (" + std::to_string(watchdog) + " s)");
  }
  if (s.plant.body_model != BodyModel::Elastic) return;
  const double limit = elastic_step_limit(s.plant.elastic);
  if (s.plant.elastic.time_step > limit)
    throw ConfigError(r.file, "body.time_step",
                      "at most 2 body.damping / body.stiffness = " + std::to_string(limit) +
                          " s (the step's stability limit; raise the damping or shorten the step)");
}

}  // namespace

optimizer::Design nominal_actuator_shapes(int count, const std::string& kind, double amplitude) {
  optimizer::Design d;
  if (kind == "serpenoid") {
    std::vector<double> c, sn;
    for (int j = 0; j < 10; ++j) {
      c.push_back(amplitude * std::cos(2 * M_PI * j / 9.0));
      sn.push_back(amplitude * std::sin(2 * M_PI * j / 9.0));
    }
    return {optimizer::ShapeMode::spline(c), optimizer::ShapeMode::spline(sn)};
  }
  for (int i = 0; i < count; ++i) d.push_back(bump((i + 0.5) / count, 1.0 / count, amplitude));
  return d;
}

namespace {

// One number, or a profile along the body (evenly spaced tail to head), each in (lo, hi].
std::vector<double> profile(const YamlReader& r, const YAML::Node& n, const std::string& key,
                            double fallback, double lo, double hi) {
  if (!n) return {fallback};
  std::vector<double> out;
  if (n.IsSequence()) {
    if (n.size() < 2 || n.size() > 100)
      throw ConfigError(r.file, key, "one number or a list of 2 to 100 numbers");
    for (std::size_t i = 0; i < n.size(); ++i)
      out.push_back(r.number(n[i], key + "[" + std::to_string(i) + "]", 0, lo, hi));
  } else {
    out.push_back(r.number(n, key, fallback, lo, hi));
  }
  for (double v : out)
    if (v <= lo) throw ConfigError(r.file, key, "greater than " + std::to_string(lo));
  return out;
}

void read_body(const YamlReader& r, const YAML::Node& body, PlantSetup& s) {
  if (body)
    r.only(body, "body",
           {"model", "length", "max_half_width", "segments", "stiffness", "damping",
            "mass_per_length", "time_step"});
  const bool elastic =
      r.text(body["model"], "body.model", "kinematic", {"kinematic", "elastic"}) == "elastic";
  s.plant.body_model = elastic ? BodyModel::Elastic : BodyModel::Kinematic;
  s.plant.body_length = r.number(body["length"], "body.length", 0.3, 0.01, 10);
  s.max_half_width = r.number(body["max_half_width"], "body.max_half_width", 0.012, 1e-4, 1);
  s.plant.segments = static_cast<int>(
      r.number(body["segments"], "body.segments", 60, elastic ? 30 : 10, elastic ? 100 : 1000));
  if (!elastic) {
    for (const char* k : {"stiffness", "damping", "mass_per_length", "time_step"})
      if (body && body[k])
        throw ConfigError(r.file, std::string("body.") + k,
                          "no such key unless body.model is elastic");
    return;
  }
  ElasticBodyParams& e = s.plant.elastic;
  e.stiffness = profile(r, body["stiffness"], "body.stiffness", 0.0133, 0, 1e4);
  e.damping = profile(r, body["damping"], "body.damping", 2.1e-4, 0, 1e4);
  const double a = s.max_half_width;
  e.mass_per_length =
      r.number(body["mass_per_length"], "body.mass_per_length", 1000 * M_PI * a * a, 1e-6, 1e4);
  e.rotary_inertia = e.mass_per_length * a * a / 4;
  e.time_step = r.number(body["time_step"], "body.time_step", 1e-3, 1e-6, 0.1);
}

// The elastic body's water: drag coefficients from the viscosity (slender-body resistive-force
// theory, Lauga & Powers 2009) or given; at high Re the added mass and quadratic drag from the
// density and drag coefficients of a cylinder of the body's width.
void read_elastic_water(const YamlReader& r, const YAML::Node& fluid, PlantSetup& s) {
  ElasticWater& w = s.plant.elastic.water;
  w.high_re = s.plant.fluid.re == optimizer::Regime::High;
  const double a = s.max_half_width, len = s.plant.body_length;
  for (const char* k : {"drag_ratio", "slenderness"})
    if (fluid && fluid[k])
      throw ConfigError(r.file, std::string("fluid.") + k,
                        "no such key for body.model elastic (its water is given in SI units)");
  if (!w.high_re) {
    const double mu = r.number(fluid["viscosity"], "fluid.viscosity", 100, 1e-4, 1e6);
    const double lg = std::log(len / a);
    if (lg <= 0.5) throw ConfigError(r.file, "body.max_half_width", "less than body.length / 1.65");
    w.normal_drag =
        r.number(fluid["normal_drag"], "fluid.normal_drag", 4 * M_PI * mu / (lg + 0.5), 1e-9, 1e9);
    w.tangential_drag = r.number(fluid["tangential_drag"], "fluid.tangential_drag",
                                 2 * M_PI * mu / (lg - 0.5), 1e-9, 1e9);
    return;
  }
  const double rho = r.number(fluid["density"], "fluid.density", 1000, 1, 1e5);
  w.added_mass =
      r.number(fluid["added_mass_coefficient"], "fluid.added_mass_coefficient", 1, 0, 10) * rho *
      M_PI * a * a;
  w.normal_quadratic =
      0.5 * rho * 2 * a *
      r.number(fluid["normal_drag_coefficient"], "fluid.normal_drag_coefficient", 1.0, 0, 10);
  w.tangential_quadratic = 0.5 * rho * M_PI * 2 * a *
                           r.number(fluid["tangential_drag_coefficient"],
                                    "fluid.tangential_drag_coefficient", 0.01, 0, 10);
  if (fluid)
    w.trailing_edge = r.flag(fluid["trailing_edge"], "fluid.trailing_edge", w.trailing_edge);
}

void read_fluid(const YamlReader& r, const YAML::Node& fluid, PlantSetup& s) {
  if (fluid)
    r.only(fluid, "fluid",
           {"re", "drag_ratio", "slenderness", "viscosity", "normal_drag", "tangential_drag",
            "density", "added_mass_coefficient", "normal_drag_coefficient",
            "tangential_drag_coefficient", "trailing_edge"});
  s.plant.fluid.re = r.text(fluid["re"], "fluid.re", "low", {"low", "high"}) == "low"
                         ? optimizer::Regime::Low
                         : optimizer::Regime::High;
  if (s.plant.body_model == BodyModel::Elastic) return read_elastic_water(r, fluid, s);
  for (const char* k :
       {"viscosity", "normal_drag", "tangential_drag", "density", "added_mass_coefficient",
        "normal_drag_coefficient", "tangential_drag_coefficient", "trailing_edge"})
    if (fluid && fluid[k])
      throw ConfigError(r.file, std::string("fluid.") + k,
                        "no such key unless body.model is elastic");
  s.plant.fluid.drag_ratio = r.number(fluid["drag_ratio"], "fluid.drag_ratio", 2.0, 1.0, 100.0);
  s.plant.fluid.slenderness =
      r.number(fluid["slenderness"], "fluid.slenderness", 100.0, 2.0, 10000.0);
}

std::vector<double> per_actuator(const YamlReader& r, const YAML::Node& n, const std::string& key,
                                 int count, double fallback, double lo, double hi) {
  std::vector<double> v(static_cast<std::size_t>(count), fallback);
  if (!n) return v;
  if (!n.IsSequence()) {
    v.assign(v.size(), r.number(n, key, fallback, lo, hi));
    return v;
  }
  if (static_cast<int>(n.size()) != count)
    throw ConfigError(r.file, key, "one number or " + std::to_string(count) + " numbers");
  for (int i = 0; i < count; ++i)
    v[static_cast<std::size_t>(i)] =
        r.number(n[i], key + "[" + std::to_string(i) + "]", fallback, lo, hi);
  return v;
}

void read_actuators(const YamlReader& r, const YAML::Node& act, PlantSetup& s) {
  if (act)
    r.only(act, "actuators",
           {"count", "shapes", "amplitude", "time_constant", "gain", "saturation", "dead_band",
            "dead_time", "hysteresis", "footprints", "profile"});
  const int count = static_cast<int>(r.number(act["count"], "actuators.count", 2, 1, 16));
  const std::string shapes =
      r.text(act["shapes"], "actuators.shapes", count == 2 ? "serpenoid" : "segments",
             {"serpenoid", "segments"});
  const double amplitude = r.number(act["amplitude"], "actuators.amplitude", 6.5, 0.01, 100);
  if (shapes == "serpenoid" && count != 2)
    throw ConfigError(r.file, "actuators.shapes", "'segments' unless actuators.count is 2");
  if (act && act["footprints"] && shapes != "segments")
    throw ConfigError(r.file, "actuators.footprints",
                      "no such key unless actuators.shapes is segments");
  if (act && act["profile"] && !act["footprints"])
    throw ConfigError(r.file, "actuators.profile", "no such key without actuators.footprints");
  s.plant.actuator_shapes = act && act["footprints"]
                                ? footprint_shapes(r, act, count, amplitude)
                                : nominal_actuator_shapes(count, shapes, amplitude);
  ActuatorModel m;
  m.time_constant = r.number(act["time_constant"], "actuators.time_constant", 0.08, 0, 10);
  m.saturation = r.number(act["saturation"], "actuators.saturation", 1.2, 0.01, 3.2);
  m.dead_band = r.number(act["dead_band"], "actuators.dead_band", 0.02, 0, 0.5);
  const auto gains = per_actuator(r, act["gain"], "actuators.gain", count, 1, 0, 10);
  const auto delays = per_actuator(r, act["dead_time"], "actuators.dead_time", count, 0, 0, 1);
  const auto backlash =
      per_actuator(r, act["hysteresis"], "actuators.hysteresis", count, 0, 0, 0.5);
  for (std::size_t i = 0; i < gains.size(); ++i) {
    ActuatorModel a = m;
    a.gain = gains[i];
    a.dead_time = delays[i];
    a.hysteresis = backlash[i];
    s.plant.actuators.push_back(a);
  }
}

}  // namespace

// A flat top with raised-cosine ramps over a fifth of the footprint at each end, on control
// points fine enough (every 0.01 L) that the natural spline does not ring at the ramps.
optimizer::ShapeMode flat_top(double a, double b, double amplitude) {
  const double ramp = 0.2 * (b - a);
  std::vector<double> p;
  for (int j = 0; j <= 100; ++j) {
    const double s = j / 100.0, edge = std::min(s - a, b - s);
    p.push_back(edge <= 0      ? 0.0
                : edge >= ramp ? amplitude
                               : amplitude * 0.5 * (1 - std::cos(M_PI * edge / ramp)));
  }
  return optimizer::ShapeMode::spline(p);
}

optimizer::Design footprint_bumps(const std::vector<std::array<double, 2>>& footprints,
                                  double amplitude, FootprintProfile profile) {
  optimizer::Design d;
  for (const auto& [a, b] : footprints)
    d.push_back(profile == FootprintProfile::kFlat ? flat_top(a, b, amplitude)
                                                   : bump(0.5 * (a + b), 0.5 * (b - a), amplitude));
  return d;
}

// Footprints [start, end] along the body (fractions of its length, tail 0, head 1): each
// segment actuator's raised-cosine bump spans its own.
optimizer::Design footprint_shapes(const YamlReader& r, const YAML::Node& act, int count,
                                   double amplitude) {
  const YAML::Node n = act["footprints"];
  if (!n.IsSequence() || static_cast<int>(n.size()) != count)
    throw ConfigError(r.file, "actuators.footprints",
                      std::to_string(count) + " pairs [start, end]");
  std::vector<std::array<double, 2>> f;
  for (int i = 0; i < count; ++i) {
    const std::string key = "actuators.footprints[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2)
      throw ConfigError(r.file, key, "a pair [start, end]");
    const double a = r.number(n[i][0], key + "[0]", 0, 0, 1),
                 b = r.number(n[i][1], key + "[1]", 0, 0, 1);
    if (b - a < 0.1) throw ConfigError(r.file, key, "end at least 0.1 past start, within [0, 1]");
    f.push_back({a, b});
  }
  const bool flat =
      r.text(act["profile"], "actuators.profile", "cosine", {"cosine", "flat"}) == "flat";
  return footprint_bumps(f, amplitude, flat ? FootprintProfile::kFlat : FootprintProfile::kCosine);
}

PlantSetup read_plant_config(const std::string& path) {
  const YamlReader r{path};
  const YAML::Node root = r.load();
  r.only(root, "", {"seed", "body", "fluid", "actuators", "controller", "camera", "tank"});
  PlantSetup s;
  s.seed = static_cast<std::uint32_t>(r.number(root["seed"], "seed", 1, 0, 4294967295.0));
  read_body(r, r.section(root, "body"), s);
  read_fluid(r, r.section(root, "fluid"), s);
  read_actuators(r, r.section(root, "actuators"), s);
  const int count = static_cast<int>(s.plant.actuators.size());

  const YAML::Node ctl = r.section(root, "controller");
  if (ctl) r.only(ctl, "controller", {"node_id", "fd", "watchdog_ms"});
  s.plant.controller.protocol.node_id =
      static_cast<std::uint8_t>(r.number(ctl["node_id"], "controller.node_id", 1, 1, 126));
  s.plant.controller.protocol.channels = static_cast<std::uint8_t>(count);
  if (ctl)
    s.plant.controller.protocol.fd =
        r.flag(ctl["fd"], "controller.fd", s.plant.controller.protocol.fd);
  s.plant.controller.watchdog_timeout_us = static_cast<std::uint32_t>(
      1000 * r.number(ctl["watchdog_ms"], "controller.watchdog_ms", 150, 10, 5000));

  check_timing(r, s);

  read_camera(r, r.section(root, "camera"), s.camera);

  const YAML::Node tank = r.section(root, "tank");
  if (tank) r.only(tank, "tank", {"x_min", "x_max", "y_min", "y_max", "wall_margin"});
  s.plant.tank.x_min = r.number(tank["x_min"], "tank.x_min", -0.6, -100, 100);
  s.plant.tank.x_max = r.number(tank["x_max"], "tank.x_max", 0.6, -100, 100);
  s.plant.tank.y_min = r.number(tank["y_min"], "tank.y_min", -0.4, -100, 100);
  s.plant.tank.y_max = r.number(tank["y_max"], "tank.y_max", 0.4, -100, 100);
  s.wall_margin = r.number(tank["wall_margin"], "tank.wall_margin", 0.05, 0, 10);
  if (s.plant.tank.x_max <= s.plant.tank.x_min)
    throw ConfigError(path, "tank.x_max", "greater than tank.x_min");
  if (s.plant.tank.y_max <= s.plant.tank.y_min)
    throw ConfigError(path, "tank.y_max", "greater than tank.y_min");
  return s;
}

}  // namespace swimbench::bench
