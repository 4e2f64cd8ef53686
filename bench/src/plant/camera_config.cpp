#include "camera_config.hpp"

#include <yaml-cpp/yaml.h>

namespace swimbench::bench {
namespace {

cv::Point2d point(const YamlReader& r, const YAML::Node& n, const std::string& key, double lim) {
  if (!n.IsSequence() || n.size() != 2) throw ConfigError(r.file, key, "[x, y] in metres");
  return {r.number(n[0], key + "[0]", 0, -lim, lim), r.number(n[1], key + "[1]", 0, -lim, lim)};
}

void read_lens(const YamlReader& r, const YAML::Node& cam, CameraConfig& c) {
  if (cam && cam["distortion"]) {
    const YAML::Node d = cam["distortion"];
    if (!d.IsSequence() || d.size() != 5)
      throw ConfigError(r.file, "camera.distortion", "five numbers: k1 k2 p1 p2 k3");
    for (std::size_t i = 0; i < 5; ++i) {
      c.lens.distortion.push_back(r.number(d[i], "camera.distortion[" + std::to_string(i) + "]", 0,
                                           i < 2 || i == 4 ? -1 : -0.05,
                                           i < 2 || i == 4 ? 1 : 0.05));
    }
  }
  c.lens.keystone = r.number(cam["keystone"], "camera.keystone", 0, 0, 0.2);
}

void read_glare(const YamlReader& r, const YAML::Node& g, vision::TankArtefacts& a) {
  if (!g) return;
  if (!g.IsSequence()) throw ConfigError(r.file, "camera.glare", "a list of patches");
  for (std::size_t i = 0; i < g.size(); ++i) {
    const std::string key = "camera.glare[" + std::to_string(i) + "]";
    r.only(g[i], key, {"centre", "sweep", "period", "radius", "level"});
    vision::Glare p;
    if (g[i]["centre"]) p.centre = point(r, g[i]["centre"], key + ".centre", 100);
    if (g[i]["sweep"]) p.sweep = point(r, g[i]["sweep"], key + ".sweep", 100);
    p.period_s = r.number(g[i]["period"], key + ".period", p.period_s, 0.1, 3600);
    p.radius = r.number(g[i]["radius"], key + ".radius", p.radius, 0.001, 10);
    p.level = r.number(g[i]["level"], key + ".level", p.level, 0, 255);
    a.glare.push_back(p);
  }
}

void read_artefacts(const YamlReader& r, const YAML::Node& cam, vision::TankArtefacts& a) {
  a.caustics = r.number(cam["caustics"], "camera.caustics", 0, 0, 255);
  a.caustic_cell = r.number(cam["caustic_cell"], "camera.caustic_cell", a.caustic_cell, 0.002, 1);
  a.caustic_speed = r.number(cam["caustic_speed"], "camera.caustic_speed", a.caustic_speed, 0, 10);
  a.uneven_lighting = r.number(cam["uneven_lighting"], "camera.uneven_lighting", 0, 0, 255);
  read_glare(r, cam["glare"], a);
  a.bubbles = static_cast<int>(r.number(cam["bubbles"], "camera.bubbles", 0, 0, 1000));
  a.bubble_radius =
      r.number(cam["bubble_radius"], "camera.bubble_radius", a.bubble_radius, 0.0005, 0.05);
  a.tether = r.flag(cam["tether"], "camera.tether", false);
  a.tether_attach = r.number(cam["tether_attach"], "camera.tether_attach", a.tether_attach, 0, 1);
  if (cam && cam["tether_anchor"])
    a.tether_anchor = point(r, cam["tether_anchor"], "camera.tether_anchor", 100);
  a.contrast = r.number(cam["contrast"], "camera.contrast", 1, 0.05, 2);
  a.motion_blur = r.number(cam["motion_blur"], "camera.motion_blur", 0, 0, 1);
}

}  // namespace

void read_camera(const YamlReader& r, const YAML::Node& cam, CameraConfig& c) {
  if (cam)
    r.only(
        cam, "camera",
        {"width", "height", "fps", "noise", "pixels_per_metre", "distortion", "keystone",
         "caustics", "caustic_cell", "caustic_speed", "uneven_lighting", "glare", "bubbles",
         "bubble_radius", "tether", "tether_attach", "tether_anchor", "contrast", "motion_blur"});
  c.width = static_cast<int>(r.number(cam["width"], "camera.width", 640, 64, 8192));
  c.height = static_cast<int>(r.number(cam["height"], "camera.height", 480, 64, 8192));
  c.fps = r.number(cam["fps"], "camera.fps", 60, 1, 1000);
  c.noise = r.number(cam["noise"], "camera.noise", 4, 0, 100);
  c.pixels_per_metre =
      r.number(cam["pixels_per_metre"], "camera.pixels_per_metre", 533, 10, 100000);
  read_lens(r, cam, c);
  read_artefacts(r, cam, c.artefacts);
}

vision::SceneEffects camera_scene(const PlantSetup& setup) {
  vision::SceneEffects e;
  e.noise_sigma = setup.camera.noise;
  e.tank = setup.camera.artefacts;
  e.tank.frame_interval_s = 1.0 / setup.camera.fps;
  e.tank.seed = setup.seed + 7;
  return e;
}

}  // namespace swimbench::bench
