#include "swimbench/bench/plant/plant_config.hpp"

#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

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

PlantSetup read_plant_config(const std::string& path) {
  const YamlReader r{path};
  const YAML::Node root = r.load();
  r.only(root, "", {"seed", "body", "fluid", "actuators", "controller", "camera", "tank"});
  PlantSetup s;
  s.seed = static_cast<std::uint32_t>(r.number(root["seed"], "seed", 1, 0, 4294967295.0));

  const YAML::Node body = root["body"];
  if (body) r.only(body, "body", {"length", "max_half_width", "segments"});
  s.plant.body_length = r.number(body["length"], "body.length", 0.3, 0.01, 10);
  s.max_half_width = r.number(body["max_half_width"], "body.max_half_width", 0.012, 1e-4, 1);
  s.plant.segments = static_cast<int>(r.number(body["segments"], "body.segments", 60, 10, 1000));

  const YAML::Node fluid = root["fluid"];
  if (fluid) r.only(fluid, "fluid", {"re", "drag_ratio", "slenderness"});
  s.plant.fluid.re = r.text(fluid["re"], "fluid.re", "low", {"low", "high"}) == "low"
                         ? optimizer::Regime::Low
                         : optimizer::Regime::High;
  s.plant.fluid.drag_ratio = r.number(fluid["drag_ratio"], "fluid.drag_ratio", 2.0, 1.0, 100.0);
  s.plant.fluid.slenderness =
      r.number(fluid["slenderness"], "fluid.slenderness", 100.0, 2.0, 10000.0);

  const YAML::Node act = root["actuators"];
  if (act)
    r.only(act, "actuators",
           {"count", "shapes", "amplitude", "time_constant", "gain", "saturation", "dead_band"});
  const int count = static_cast<int>(r.number(act["count"], "actuators.count", 2, 1, 16));
  const std::string shapes =
      r.text(act["shapes"], "actuators.shapes", count == 2 ? "serpenoid" : "segments",
             {"serpenoid", "segments"});
  const double amplitude = r.number(act["amplitude"], "actuators.amplitude", 6.5, 0.01, 100);
  if (shapes == "serpenoid" && count != 2) {
    throw PlantConfigError(path, "actuators.shapes", "'segments' unless actuators.count is 2");
  }
  s.plant.actuator_shapes = nominal_actuator_shapes(count, shapes, amplitude);
  ActuatorModel m;
  m.time_constant = r.number(act["time_constant"], "actuators.time_constant", 0.08, 0, 10);
  m.saturation = r.number(act["saturation"], "actuators.saturation", 1.2, 0.01, 3.2);
  m.dead_band = r.number(act["dead_band"], "actuators.dead_band", 0.02, 0, 0.5);
  std::vector<double> gains(static_cast<std::size_t>(count), 1.0);
  if (act && act["gain"]) {
    if (act["gain"].IsSequence()) {
      if (static_cast<int>(act["gain"].size()) != count) {
        throw PlantConfigError(path, "actuators.gain",
                               "one number or " + std::to_string(count) + " numbers");
      }
      for (int i = 0; i < count; ++i) {
        gains[static_cast<std::size_t>(i)] =
            r.number(act["gain"][i], "actuators.gain[" + std::to_string(i) + "]", 1, 0, 10);
      }
    } else {
      gains.assign(static_cast<std::size_t>(count),
                   r.number(act["gain"], "actuators.gain", 1, 0, 10));
    }
  }
  for (int i = 0; i < count; ++i) {
    ActuatorModel a = m;
    a.gain = gains[static_cast<std::size_t>(i)];
    s.plant.actuators.push_back(a);
  }

  const YAML::Node ctl = root["controller"];
  if (ctl) r.only(ctl, "controller", {"node_id", "fd", "watchdog_ms"});
  s.plant.controller.protocol.node_id =
      static_cast<std::uint8_t>(r.number(ctl["node_id"], "controller.node_id", 1, 1, 126));
  s.plant.controller.protocol.channels = static_cast<std::uint8_t>(count);
  if (ctl && ctl["fd"]) {
    try {
      s.plant.controller.protocol.fd = ctl["fd"].as<bool>();
    } catch (const YAML::Exception&) {
      throw PlantConfigError(path, "controller.fd", "true or false");
    }
  }
  s.plant.controller.watchdog_timeout_us = static_cast<std::uint32_t>(
      1000 * r.number(ctl["watchdog_ms"], "controller.watchdog_ms", 150, 10, 5000));

  const YAML::Node cam = root["camera"];
  if (cam)
    r.only(cam, "camera",
           {"width", "height", "fps", "noise", "pixels_per_metre", "distortion", "keystone"});
  s.camera.width = static_cast<int>(r.number(cam["width"], "camera.width", 640, 64, 8192));
  s.camera.height = static_cast<int>(r.number(cam["height"], "camera.height", 480, 64, 8192));
  s.camera.fps = r.number(cam["fps"], "camera.fps", 60, 1, 1000);
  s.camera.noise = r.number(cam["noise"], "camera.noise", 4, 0, 100);
  s.camera.pixels_per_metre =
      r.number(cam["pixels_per_metre"], "camera.pixels_per_metre", 533, 10, 100000);
  if (cam && cam["distortion"]) {
    const YAML::Node d = cam["distortion"];
    if (!d.IsSequence() || d.size() != 5)
      throw PlantConfigError(path, "camera.distortion", "five numbers: k1 k2 p1 p2 k3");
    for (std::size_t i = 0; i < 5; ++i) {
      s.camera.lens.distortion.push_back(
          r.number(d[i], "camera.distortion[" + std::to_string(i) + "]", 0,
                   i < 2 || i == 4 ? -1 : -0.05, i < 2 || i == 4 ? 1 : 0.05));
    }
  }
  s.camera.lens.keystone = r.number(cam["keystone"], "camera.keystone", 0, 0, 0.2);

  const YAML::Node tank = root["tank"];
  if (tank) r.only(tank, "tank", {"x_min", "x_max", "y_min", "y_max", "wall_margin"});
  s.plant.tank.x_min = r.number(tank["x_min"], "tank.x_min", -0.6, -100, 100);
  s.plant.tank.x_max = r.number(tank["x_max"], "tank.x_max", 0.6, -100, 100);
  s.plant.tank.y_min = r.number(tank["y_min"], "tank.y_min", -0.4, -100, 100);
  s.plant.tank.y_max = r.number(tank["y_max"], "tank.y_max", 0.4, -100, 100);
  s.wall_margin = r.number(tank["wall_margin"], "tank.wall_margin", 0.05, 0, 10);
  if (s.plant.tank.x_max <= s.plant.tank.x_min)
    throw PlantConfigError(path, "tank.x_max", "greater than tank.x_min");
  if (s.plant.tank.y_max <= s.plant.tank.y_min)
    throw PlantConfigError(path, "tank.y_max", "greater than tank.y_min");
  return s;
}

}  // namespace swimbench::bench
