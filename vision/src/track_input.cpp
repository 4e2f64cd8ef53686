#include "swimbench/vision/track_input.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace swimbench::vision {
namespace {

using json = nlohmann::json;

constexpr double kMaxPosition = 1e3;   // metres: no tank is larger
constexpr double kMaxCurvature = 1e6;  // 1/m: a micrometre radius
constexpr double kMaxTime = 1e9;       // seconds: three decades of recording
constexpr std::size_t kMaxPoints = 100000;
constexpr std::size_t kMaxLine = std::size_t{16} << 20;

[[noreturn]] void refuse(const std::string& field, const std::string& why) {
  throw TrackLineError(field + ": " + why);
}

double number(const json& j, const std::string& field, double limit) {
  if (!j.is_number()) refuse(field, "not a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || std::abs(v) > limit) refuse(field, "outside +-" + json(limit).dump());
  return v;
}

const json& member(const json& j, const char* field) {
  const auto it = j.find(field);
  if (it == j.end()) refuse(field, "missing");
  return *it;
}

cv::Point2d point(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 2) refuse(field, "not a pair [x, y]");
  return {number(j[0], field, kMaxPosition), number(j[1], field, kMaxPosition)};
}

TrackFailure failure_named(const std::string& reason) {
  for (TrackFailure f : {TrackFailure::kBadFrame, TrackFailure::kNoBody,
                         TrackFailure::kSeveralBodies, TrackFailure::kCoiled, TrackFailure::kLength,
                         TrackFailure::kHeadUnknown, TrackFailure::kFlip, TrackFailure::kShape})
    if (reason == describe(f)) return f;
  if (reason == "head end unknown (no marker, no earlier frame)") return TrackFailure::kHeadUnknown;
  return TrackFailure::kNoBody;  // a reason of a later version: the frame is invalid all the same
}

void read_invalid(const json& j, TrackedFrame& f) {
  if (const auto r = j.find("reason"); r != j.end() && r->is_string()) {
    f.failure = failure_named(r->get<std::string>());
    if (f.failure == TrackFailure::kNoBody && r->get<std::string>() != describe(f.failure))
      f.detail = r->get<std::string>();
  }
  if (const auto d = j.find("detail"); d != j.end() && d->is_string())
    f.detail += (f.detail.empty() ? "" : "; ") + d->get<std::string>();
}

void read_body(const json& j, TrackedFrame& f) {
  f.body.centre = point(member(j, "centroid"), "centroid");
  f.body.heading = number(member(j, "heading"), "heading", 1e6);
  const json& b = member(j, "backbone");
  const json& k = member(j, "curvature");
  if (!b.is_array() || b.size() < 2 || b.size() > kMaxPoints)
    refuse("backbone", "not an array of 2 to 100000 points");
  if (!k.is_array() || k.size() != b.size())
    refuse("curvature", "not an array of one number per backbone point");
  for (std::size_t i = 0; i < b.size(); ++i) {
    f.backbone.push_back(point(b[i], "backbone"));
    f.curvature.push_back(number(k[i], "curvature", kMaxCurvature));
  }
  f.length = curve_length(f.backbone);
  if (const auto q = j.find("quality"); q != j.end() && q->is_object()) {
    if (const auto r = q->find("residual_px"); r != q->end())
      f.residual_px = number(*r, "quality.residual_px", 1e6);
    if (const auto h = q->find("head_from_marker"); h != q->end() && h->is_boolean())
      f.head_from_marker = h->get<bool>();
  }
}

}  // namespace

TrackedFrame parse_track_line(std::string_view line) {
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded()) throw TrackLineError("not JSON");
  if (!j.is_object()) throw TrackLineError("not a JSON object");
  TrackedFrame f;
  const json& frame = member(j, "frame");
  if (!frame.is_number_integer() || frame.get<double>() < 0 || frame.get<double>() > 1e15)
    refuse("frame", "not a frame number (0 or more)");
  f.frame = frame.get<long>();
  f.t = number(member(j, "t"), "t", kMaxTime);
  const json& valid = member(j, "valid");
  if (!valid.is_boolean()) refuse("valid", "not true or false");
  f.valid = valid.get<bool>();
  if (f.valid) {
    f.failure = TrackFailure::kNone;
    read_body(j, f);
  } else {
    read_invalid(j, f);
  }
  return f;
}

TrackFile read_track_lines(std::istream& in) {
  TrackFile out;
  std::string text;
  long number = 0;
  std::size_t points = 0;  // of the first valid frame
  while (std::getline(in, text)) {
    ++number;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    ++out.lines;
    try {
      if (text.size() > kMaxLine) throw TrackLineError("longer than 16 MiB");
      TrackedFrame f = parse_track_line(text);
      if (!out.frames.empty() && f.frame <= out.frames.back().frame)
        throw TrackLineError("frame: " + std::to_string(f.frame) + " after frame " +
                             std::to_string(out.frames.back().frame));
      if (!out.frames.empty() && f.t < out.frames.back().t)
        throw TrackLineError("t: earlier than the frame before");
      if (f.valid && points != 0 && f.backbone.size() != points)
        throw TrackLineError("backbone: " + std::to_string(f.backbone.size()) +
                             " points where the first valid frame had " + std::to_string(points));
      if (f.valid && points == 0) points = f.backbone.size();
      out.frames.push_back(std::move(f));
    } catch (const TrackLineError& e) {
      ++out.refused;
      if (out.refusals.size() < 20)
        out.refusals.push_back("line " + std::to_string(number) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace swimbench::vision
