#include "swimbench/bench/plant/actuate_config.hpp"

#include "swimbench/bench/plant/plant_config.hpp"
#include "yaml_reader.hpp"

namespace swimbench::bench {

namespace drv = swimbench::drivers;

ActuateConfig read_actuate_config(const std::string& path) {
  const YamlReader r{path};
  const YAML::Node root = r.load();
  r.only(root, "",
         {"controller", "rate_hz", "actuators", "envelope", "recovery", "command_timeout_ms"});
  ActuateConfig c;
  const YAML::Node ctl = r.section(root, "controller");
  if (ctl) r.only(ctl, "controller", {"node_id", "fd"});
  c.client.protocol.node_id =
      static_cast<std::uint8_t>(r.number(ctl["node_id"], "controller.node_id", 1, 1, 126));
  if (ctl) c.client.protocol.fd = r.flag(ctl["fd"], "controller.fd", c.client.protocol.fd);
  c.client.rate_hz = r.number(root["rate_hz"], "rate_hz", 200, 10, 2000);
  const YAML::Node act = r.section(root, "actuators");
  if (act)
    r.only(act, "actuators", {"count", "shapes", "amplitude", "gain", "footprints", "profile"});
  const int count = static_cast<int>(r.number(act["count"], "actuators.count", 2, 1, 16));
  const std::string kind = r.text(act["shapes"], "actuators.shapes",
                                  count == 2 ? "serpenoid" : "segments", {"serpenoid", "segments"});
  if (kind == "serpenoid" && count != 2)
    throw ConfigError(path, "actuators.shapes", "'segments' unless count is 2");
  const double amplitude = r.number(act["amplitude"], "actuators.amplitude", 6.5, 0.01, 100);
  if (act && act["footprints"] && kind != "segments")
    throw ConfigError(path, "actuators.footprints",
                      "no such key unless actuators.shapes is segments");
  if (act && act["profile"] && !act["footprints"])
    throw ConfigError(path, "actuators.profile", "no such key without actuators.footprints");
  c.shapes = act && act["footprints"] ? footprint_shapes(r, act, count, amplitude)
                                      : nominal_actuator_shapes(count, kind, amplitude);
  c.gains.assign(static_cast<std::size_t>(count),
                 r.number(act["gain"], "actuators.gain", 1.0, 0.01, 10));
  c.client.protocol.channels = static_cast<std::uint8_t>(count);
  const YAML::Node env = r.section(root, "envelope");
  if (env) r.only(env, "envelope", {"min", "max", "max_step"});
  drv::ChannelLimits lim{r.number(env["min"], "envelope.min", -1.0, -3.2, 0.0),
                         r.number(env["max"], "envelope.max", 1.0, 0.0, 3.2),
                         r.number(env["max_step"], "envelope.max_step", 0.05, 1e-4, 3.2)};
  c.client.envelope = drv::ActuatorEnvelope(static_cast<unsigned>(count), lim);
  c.client.recovery =
      r.text(root["recovery"], "recovery", "restart", {"restart", "manual"}) == "restart"
          ? drv::RecoveryPolicy::kRestart
          : drv::RecoveryPolicy::kManual;
  c.command_timeout_us = static_cast<std::uint64_t>(
      1000 * r.number(root["command_timeout_ms"], "command_timeout_ms", 500, 10, 60000));
  return c;
}

}  // namespace swimbench::bench
