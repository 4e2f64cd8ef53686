#include "swimbench/vision/track_output.hpp"

#include <nlohmann/json.hpp>

namespace swimbench::vision {

std::string track_json_line(const TrackedFrame& f) {
  nlohmann::json j;
  j["frame"] = f.frame;
  j["t"] = f.t;
  j["valid"] = f.valid;
  if (!f.valid) {
    j["reason"] = describe(f.failure);
    if (!f.detail.empty()) j["detail"] = f.detail;
    return j.dump();
  }
  j["centroid"] = {f.body.centre.x, f.body.centre.y};
  j["heading"] = f.body.heading;
  nlohmann::json backbone = nlohmann::json::array();
  for (const auto& p : f.backbone) backbone.push_back({p.x, p.y});
  j["backbone"] = backbone;
  j["curvature"] = f.curvature;
  j["quality"] = {{"residual_px", f.residual_px},
                  {"length", f.length},
                  {"head_from_marker", f.head_from_marker}};
  return j.dump();
}

}  // namespace swimbench::vision
