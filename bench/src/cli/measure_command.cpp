// `swimbench measure TRACK.jsonl --period T`: a recorded track (`swimbench track --out`) measured
// again offline, the way a trial measures its frames (vision/track_summary.hpp), as one JSON
// object on stdout.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "swimbench/bench/commands.hpp"
#include "swimbench/vision/track_input.hpp"
#include "swimbench/vision/track_summary.hpp"

namespace swimbench::bench {
namespace {

namespace vis = swimbench::vision;
using json = nlohmann::ordered_json;  // the keys in the order a reader expects them

struct MeasureArguments {
  std::string track;
  vis::TrackSummaryOptions summary;
  std::optional<double> start;
  double body_length = 0;
};

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json per_cycle_json(const vis::TrackSummary& s, double body_length) {
  const vis::CycleDisplacement& d = s.per_cycle;
  if (!d.valid) return {{"valid", false}, {"reason", d.reason}};
  json j = {{"valid", true}, {"cycles", d.cycles},   {"x_m", d.x},
            {"y_m", d.y},    {"theta_rad", d.theta}, {"cycle_x_m", s.cycle_x}};
  if (body_length > 0) j["body_lengths"] = d.x / body_length;
  return j;
}

json summary_json(const vis::TrackSummary& s, const vis::TrackFile& file,
                  const MeasureArguments& a) {
  json j = {{"frames", s.frames},
            {"valid_frames", s.valid_frames},
            {"refused_lines", file.refused},
            {"duration_s", s.duration},
            {"frame_interval_s", s.frame_interval},
            {"net_displacement_m", {s.net.x, s.net.y}}};
  if (a.summary.period == 0) return j;
  j["period_s"] = a.summary.period;
  j["start_s"] = s.start;
  j["max_gap_s"] = s.max_gap;
  j["displacement_per_cycle"] = per_cycle_json(s, a.body_length);
  json amplitude = json::array();
  for (double k : s.curvature_amplitude) amplitude.push_back(number_or_null(k));
  j["curvature_amplitude"] = s.curvature_amplitude.empty() ? json(nullptr) : amplitude;
  if (!s.curvature_reason.empty()) j["curvature_reason"] = s.curvature_reason;
  return j;
}

int run_measure(const MeasureArguments& a) {
  std::ifstream in(a.track);
  if (!in) {
    std::cerr << "swimbench measure: " << a.track << ": cannot be read\n";
    return 2;
  }
  const vis::TrackFile file = vis::read_track_lines(in);
  for (const auto& why : file.refusals)
    std::cerr << "swimbench measure: " << a.track << ": " << why << "\n";
  if (file.refused > static_cast<long>(file.refusals.size()))
    std::cerr << "swimbench measure: " << a.track << ": " << file.refused
              << " lines refused in all\n";
  vis::TrackSummaryOptions o = a.summary;
  o.start = a.start;
  vis::TrackSummary s;
  try {
    s = vis::summarise_track(file.frames, o);
  } catch (const std::invalid_argument& e) {
    std::cerr << "swimbench measure: " << e.what() << "\n";
    return 2;
  }
  std::cout << summary_json(s, file, a).dump(2) << "\n";
  // The measure of what was read stands; a refused line is bad input all the same.
  return file.refused > 0 ? 2 : 0;
}

}  // namespace

void add_measure_command(CLI::App& app, int& status) {
  auto a = std::make_shared<MeasureArguments>();
  CLI::App* c = app.add_subcommand(
      "measure", "Measure a recorded track (swimbench track --out) the way a trial does");
  c->add_option("track", a->track, "a swimbench.track/1 JSON Lines file")->required();
  c->add_option("--period", a->summary.period,
                "gait period in seconds: the displacement per cycle and the curvature's amplitude")
      ->check(CLI::PositiveNumber);
  c->add_option("--start", a->start,
                "the first cycle's start, seconds (default: the first valid frame)");
  c->add_option("--max-gap", a->summary.max_gap,
                "seconds a pose may be interpolated across (default: three frame intervals)")
      ->check(CLI::PositiveNumber);
  c->add_option("--phase-bins", a->summary.phase_bins, "phase bins of the curvature field")
      ->check(CLI::Range(2, 360));
  c->add_option("--body-length", a->body_length, "metres: also report body lengths per cycle")
      ->check(CLI::PositiveNumber);
  c->callback([a, &status] { status = run_measure(*a); });
}

}  // namespace swimbench::bench
