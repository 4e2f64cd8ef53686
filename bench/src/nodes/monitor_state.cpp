#include "monitor_state.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace swimbench::bench::monitor {
namespace {

using nlohmann::json;

double age(std::int64_t utime, std::int64_t now) {
  return utime > 0 ? static_cast<double>(now - utime) * 1e-6 : -1.0;
}

// NaN and infinities are no JSON numbers: null, so that the page shows a gap.
json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
  return a;
}

// What the setpoints sent ask of the body (the lab's footprints times each setpoint), in 1/m by
// the tracked length; null without --actuate, before a tracked body or when the robot reports
// another number of actuators than the lab's model has.
json commanded_curvature(const RigState& s) {
  const std::vector<double>& u = s.actuators.sent;
  if (s.footprints.empty() || u.size() != s.footprints.size() || !(s.body_length_m > 0))
    return nullptr;
  std::vector<double> k(s.footprints.front().size(), 0.0);
  for (std::size_t i = 0; i < u.size(); ++i)
    for (std::size_t j = 0; j < k.size(); ++j) k[j] += u[i] * s.footprints[i][j];
  for (double& v : k) v /= s.body_length_m;
  return numbers(k);
}

}  // namespace

std::string state_json(RigState& s, std::int64_t now) {
  std::lock_guard<std::mutex> lock(s.mutex);
  json j;
  json nodes = json::object();
  for (const auto& [name, n] : s.nodes)
    nodes[name] = {{"state", n.state},
                   {"detail", n.detail},
                   {"age_s", age(n.utime, now)},
                   {"messages_in", n.messages_in},
                   {"messages_rejected", n.messages_rejected},
                   {"resident_bytes", n.resident_bytes}};
  j["nodes"] = nodes;
  const ActuatorsSeen& a = s.actuators;
  j["actuators"] = {{"age_s", age(a.utime, now)},      {"plan_id", a.plan_id},
                    {"client_state", a.client_state},  {"fault", a.fault},
                    {"node_state", a.node_state},      {"vent_reason", a.vent_reason},
                    {"commander", a.commander},        {"sent", numbers(a.sent)},
                    {"measured", numbers(a.measured)}, {"magnitude_clamps", a.magnitude_clamps},
                    {"slew_clamps", a.slew_clamps}};
  j["body"] = {{"age_s", age(s.body.utime, now)},
               {"frame", s.body.frame},
               {"valid", s.body.valid},
               {"reason", s.body.reason},
               {"curvature", numbers(s.body.curvature)},
               {"commanded_curvature", commanded_curvature(s)},
               {"length_m", s.body_length_m > 0 ? json(s.body_length_m) : json(nullptr)}};
  j["actuators_modelled"] = s.footprints.size();
  j["camera"] = {{"frame", s.frame_number},
                 {"age_s", age(s.frame_utime, now)},
                 {"frames", s.frames},
                 {"lost", s.frames_lost}};
  j["plan"] = s.plan;
  j["last_trial"] = s.last_trial;
  j["running_trial"] = {{"line", s.running_trial}, {"age_s", age(s.running_utime, now)}};
  j["last_estop"] = s.last_estop;
  j["undecodable"] = s.undecodable;
  json refused = json::object();
  std::int64_t total = 0;
  for (const auto& [status, count] : s.refused) {
    refused[std::to_string(status)] = count;
    total += count;
  }
  j["requests"] = {{"served", s.served}, {"refused", total}, {"refused_by_status", refused}};
  return j.dump();
}

}  // namespace swimbench::bench::monitor
