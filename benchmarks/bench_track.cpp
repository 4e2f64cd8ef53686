// Tracking accuracy and speed on rendered frames with known truth (a bench-style command that
// prints a table; not a test):
//   build/release/benchmarks/bench_track [--frames 10000] [--size 640x480] [--seed 1]
//   build/release/benchmarks/bench_track --artefacts [--frames 3000] [--only TEXT]   one row per
//     tank artefact (--only: the rows whose name contains TEXT; --estimated-background: the
//     tracker given no background frame, as `swimbench track` without --background;
//     --dump-wrong DIR: each valid but wrong frame as DIR/<row>-<frame>-<flip|off>.png, the true
//     backbone in green and the tracked one in red, and a line on stderr per frame; --reasons:
//     each invalid frame's reason on stderr; --dump-invalid DIR: each invalid frame as
//     DIR/<row>-<frame>-invalid.png with the true backbone drawn on it)
// A travelling-wave swimmer (the paper's serpenoid amplitude) circles in the tank; frames carry a
// lighting gradient, vignetting, noise, blur, perspective and lens distortion. Reports the centre
// error (fraction of body length), curvature RMS error (fraction of peak curvature) on the
// interior 90 % and at the ends, displacement-per-cycle error, head-tail flips, invalid frames,
// and tracking time per frame on one core (rendering excluded). With --artefacts: the same swim
// with each artefact of a real tank on alone, then all of them together (tank_artefacts.hpp),
// the frames that are valid but wrong (head and tail swapped, or the backbone off the body), and
// the invalid ones by reason.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "swimbench/vision/body_tracker.hpp"
#include "swimbench/vision/cycle_analysis.hpp"
#include "swimbench/vision/frame_renderer.hpp"
#include "swimbench/vision/synthetic_swimmer.hpp"

using namespace swimbench::vision;

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1,
                    static_cast<std::size_t>(p / 100.0 * static_cast<double>(v.size())))];
}

const char* g_dump_dir = nullptr;     // --dump-wrong DIR
const char* g_invalid_dir = nullptr;  // --dump-invalid DIR
bool g_reasons = false;               // --reasons
int g_row = 0;                        // the artefact table's row, for the dump's file names

// A frame with backbones drawn on it (tank metres; a small circle at the head), written as
// DIR/<row>-<frame>-<what>.png.
void write_frame(const CameraCalibration& cal, const cv::Mat& img, const char* dir, int frame,
                 const char* what,
                 const std::vector<std::pair<std::vector<cv::Point2d>, cv::Scalar>>& backbones) {
  cv::Mat bgr;
  if (img.channels() == 1)
    cv::cvtColor(img, bgr, cv::COLOR_GRAY2BGR);
  else
    img.copyTo(bgr);
  for (const auto& [tank, colour] : backbones) {
    std::vector<cv::Point> px;
    for (const auto& p : cal.tank_to_pixels(tank)) px.emplace_back(cvRound(p.x), cvRound(p.y));
    cv::polylines(bgr, px, false, colour, 1, cv::LINE_AA);
    cv::circle(bgr, px.back(), 3, colour, 1, cv::LINE_AA);
  }
  char name[512];
  std::snprintf(name, sizeof name, "%s/%02d-%05d-%s.png", dir, g_row, frame, what);
  cv::imwrite(name, bgr);
}

const cv::Scalar kTruthColour{0, 200, 0}, kTrackedColour{0, 0, 255};

// A valid but wrong frame, for a look at why: a line on stderr, and with --dump-wrong the
// picture with the true backbone in green and the tracked one in red.
void dump_wrong(const CameraCalibration& cal, const cv::Mat& img, const TrackedFrame& out,
                const std::vector<cv::Point2d>& truth, int frame, const char* what, double off) {
  std::fprintf(stderr, "row %d frame %d: %s, worst backbone point %.1f mm from its place\n", g_row,
               frame, what, 1000 * off);
  if (g_dump_dir)
    write_frame(cal, img, g_dump_dir, frame, what,
                {{truth, kTruthColour}, {out.backbone, kTrackedColour}});
}

double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? NAN : std::sqrt(s / static_cast<double>(v.size()));
}

// A camera looking down at a slight tilt with barrel distortion: tank metres centred at the
// image centre, about `ppm` pixels per metre.
CameraCalibration tank_camera(int w, int h, double ppm) {
  LensModel lens;
  lens.distortion = {-0.12, 0.04, 0.0005, -0.0003, 0.0};
  lens.keystone = 0.04;  // the far edge (top) a few percent narrower
  return lens_camera(w, h, ppm, lens);
}

struct Stats {
  int frames = 0, invalid = 0, flips = 0, off_body = 0;
  std::map<TrackFailure, int> why_invalid;
  std::vector<double> centre_err, kappa_interior, kappa_ends, latency_ms;
  double disp_err = NAN;
  int cycles = 0;
};

Stats swim(const CameraCalibration& cal, const SceneEffects& scene, const BodyAppearance& body,
           int frames, unsigned seed, double max_gap, bool learned_background = true) {
  const double fps = 60.0;
  SyntheticSwimmer swimmer;
  swimmer.speed = 0.03;
  swimmer.turn_rate = 0.2;
  swimmer.start = {{0.0, -0.15}, 0.0};  // circles about the tank centre
  TrackerOptions options;
  options.body_length = swimmer.length;
  BodyTracker tracker(cal, options);
  if (learned_background) tracker.set_background(render_background(cal, body, scene));
  FrameRenderer renderer(cal, body, scene, seed);
  Stats st;
  std::vector<TrackedFrame> tracked;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    const std::vector<cv::Point2d> truth = swimmer.backbone(t);
    const cv::Mat img = renderer.render(truth, t);
    const auto a = std::chrono::steady_clock::now();
    TrackedFrame out = tracker.track(img, f, t);
    const auto b = std::chrono::steady_clock::now();
    st.latency_ms.push_back(std::chrono::duration<double, std::milli>(b - a).count());
    ++st.frames;
    if (!out.valid) {
      if (g_reasons) std::fprintf(stderr, "row %d frame %d: %s\n", g_row, f, out.detail.c_str());
      if (g_invalid_dir)
        write_frame(cal, img, g_invalid_dir, f, "invalid", {{truth, kTruthColour}});
      ++st.invalid;
      ++st.why_invalid[out.failure];
      tracked.push_back(out);
      continue;
    }
    const std::vector<cv::Point2d> tb = resample_by_arclength(truth, options.points);
    const std::vector<double> tk = swimmer.curvature(t, options.points);  // the wave itself
    const BodyFrame g = body_frame(tb);
    st.centre_err.push_back(cv::norm(g.centre - out.body.centre) / swimmer.length);
    double peak = 0, se = 0, se_end = 0, off = 0;
    int n = 0, n_end = 0;
    for (double k : tk) peak = std::max(peak, std::abs(k));
    const int m = options.points;
    for (int i = 0; i < m; ++i) {
      const double e = tk[i] - out.curvature[i];
      const double u = static_cast<double>(i) / (m - 1);
      (u >= 0.05 && u <= 0.95 ? se : se_end) += e * e;
      ++(u >= 0.05 && u <= 0.95 ? n : n_end);
      off = std::max(off, cv::norm(out.backbone[i] - tb[i]));
    }
    st.kappa_interior.push_back(std::sqrt(se / n) / peak);
    st.kappa_ends.push_back(std::sqrt(se_end / n_end) / peak);
    // A flip: the tracked head nearer the true tail than the true head.
    if (cv::norm(out.backbone.back() - tb.front()) < cv::norm(out.backbone.back() - tb.back())) {
      ++st.flips;
      dump_wrong(cal, img, out, tb, f, "flip", off);
    } else if (off > 2 * body.max_half_width) {
      // Off the body: a backbone point further from its true place than the body is wide.
      ++st.off_body;
      dump_wrong(cal, img, out, tb, f, "off", off);
    }
    tracked.push_back(out);
  }
  const CycleDisplacement d = displacement_per_cycle(tracked, swimmer.period, 0.0, max_gap);
  // Truth: the same average over the same whole cycles.
  double tx = 0, ty = 0;
  for (int k = 0; k < d.cycles; ++k) {
    const BodyFrame a = swimmer.frame(k * swimmer.period),
                    b = swimmer.frame((k + 1) * swimmer.period);
    const cv::Point2d dw = b.centre - a.centre;
    tx += std::cos(a.heading) * dw.x + std::sin(a.heading) * dw.y;
    ty += -std::sin(a.heading) * dw.x + std::cos(a.heading) * dw.y;
  }
  tx /= std::max(1, d.cycles);
  ty /= std::max(1, d.cycles);
  st.cycles = d.cycles;
  st.disp_err = std::hypot(d.x - tx, d.y - ty) / std::hypot(tx, ty);
  return st;
}

// The invalid frames by reason, most frequent first ("-" when all are valid).
std::string invalid_reasons(const Stats& s) {
  std::vector<std::pair<int, TrackFailure>> by_count;
  for (const auto& [why, n] : s.why_invalid) by_count.emplace_back(n, why);
  std::sort(by_count.rbegin(), by_count.rend());
  std::string out;
  for (const auto& [n, why] : by_count)
    out += (out.empty() ? "" : ", ") + std::string(describe(why)) + " " + std::to_string(n);
  return out.empty() ? "-" : out;
}

double throughput(const Stats& s) {
  double total_ms = 0;
  for (double l : s.latency_ms) total_ms += l;
  return 1000.0 * static_cast<double>(s.latency_ms.size()) / total_ms;
}

void print_plain(const Stats& s, int w, int h, unsigned seed) {
  std::printf("| %dx%d, %d frames, seed %u | value | target |\n|---|---|---|\n", w, h, s.frames,
              seed);
  std::printf(
      "| centre error, median / p99 (fraction of L) | %.3f %% / %.3f %% | median <= 0.2 %% |\n",
      100 * percentile(s.centre_err, 50), 100 * percentile(s.centre_err, 99));
  std::printf(
      "| curvature RMS error, interior 90 %% (fraction of peak), median / p99 | %.2f %% / %.2f %% "
      "| <= 5 %% |\n",
      100 * percentile(s.kappa_interior, 50), 100 * percentile(s.kappa_interior, 99));
  std::printf("| curvature RMS error, end 5 %% each side, median | %.1f %% | reported |\n",
              100 * percentile(s.kappa_ends, 50));
  std::printf("| displacement per cycle error (%d cycles) | %.2f %% | <= 1 %% |\n", s.cycles,
              100 * s.disp_err);
  std::printf("| head-tail flips | %d | 0 |\n", s.flips);
  std::printf("| invalid frames | %d | 0 |\n", s.invalid);
  std::printf("| tracking time per frame, median / p99 | %.2f / %.2f ms | |\n",
              percentile(s.latency_ms, 50), percentile(s.latency_ms, 99));
  std::printf("| throughput, one core | %.0f frames/s | 640x480 >= 300, 1280x1024 >= 100 |\n",
              throughput(s));
}

// Each artefact at a strength a real tank shows (the trial video: caustics, a lower
// contrast, a tether, bubbles, a glare patch over the body, noise of 7 grey levels).
struct Artefact {
  const char* name;
  std::function<void(SceneEffects&)> apply;
};
std::vector<Artefact> artefacts() {
  return {
      {"caustics (25 grey levels, moving)", [](SceneEffects& e) { e.tank.caustics = 25; }},
      {"uneven lighting (20)", [](SceneEffects& e) { e.tank.uneven_lighting = 20; }},
      {"glare patch sweeping over the body",
       [](SceneEffects& e) {
         e.tank.glare = {Glare{{0.0, -0.12}, {0.2, 0.05}, 5.0, 0.05, 90}};
       }},
      {"bubbles (12, rising)", [](SceneEffects& e) { e.tank.bubbles = 12; }},
      {"tether from near the head", [](SceneEffects& e) { e.tank.tether = true; }},
      {"lower contrast (0.6)", [](SceneEffects& e) { e.tank.contrast = 0.6; }},
      {"motion blur (half the interval)", [](SceneEffects& e) { e.tank.motion_blur = 0.5; }},
      {"noise 7 grey levels", [](SceneEffects& e) { e.noise_sigma = 7; }},
      {"a thin pole over the path (occlusion)",
       [](SceneEffects& e) { e.occluders = {cv::Rect2d(0.12, -0.25, 0.01, 0.2)}; }},
  };
}

void print_artefacts(const CameraCalibration& cal, int frames, unsigned seed, const char* only,
                     bool learned_background) {
  std::printf(
      "| artefact (%d frames) | valid | flips among valid | off body among valid | centre error "
      "median / p99 (of L) | curvature RMS over valid (of peak), median / RMS | displacement "
      "per cycle | frames/s | invalid frames by reason |\n|---|---|---|---|---|---|---|---|---|\n",
      frames);
  const BodyAppearance body;
  auto row = [&](const char* name, const SceneEffects& scene) {
    ++g_row;
    if (only && !std::strstr(name, only)) return;
    const Stats s = swim(cal, scene, body, frames, seed, 0.1, learned_background);
    char disp[48] = "-- (no whole cycle)";
    if (s.cycles > 0)
      std::snprintf(disp, sizeof disp, "%.2f %% (%d cycles)", 100 * s.disp_err, s.cycles);
    std::printf(
        "| %s | %.1f %% | %d | %d | %.3f %% / %.3f %% | %.1f %% / %.1f %% | %s | %.0f | %s |\n",
        name, 100.0 * (s.frames - s.invalid) / s.frames, s.flips, s.off_body,
        100 * percentile(s.centre_err, 50), 100 * percentile(s.centre_err, 99),
        100 * percentile(s.kappa_interior, 50), 100 * rms(s.kappa_interior), disp, throughput(s),
        invalid_reasons(s).c_str());
    std::fflush(stdout);
  };
  row("none", SceneEffects{});
  SceneEffects all, all_but_glare;
  for (const auto& a : artefacts()) {
    SceneEffects one;
    a.apply(one);
    row(a.name, one);
    if (std::strstr(a.name, "occlusion") != nullptr) continue;
    a.apply(all);
    if (std::strstr(a.name, "glare") == nullptr) a.apply(all_but_glare);
  }
  row("all of the above but the pole", all);
  // While the glare lies over an end of the body, that end cannot be seen (the frames say so):
  // what the rest costs.
  row("all but the pole and the glare", all_but_glare);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = -1, w = 640, h = 480;
  unsigned seed = 1;
  bool table = false;
  const char* only = nullptr;  // --only TEXT: the artefact rows whose name contains it
  bool learned_background = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--artefacts")) table = true;
    if (!std::strcmp(argv[i], "--estimated-background")) learned_background = false;
    if (!std::strcmp(argv[i], "--reasons")) g_reasons = true;
    if (i + 1 >= argc) continue;
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--size")) std::sscanf(argv[i + 1], "%dx%d", &w, &h);
    if (!std::strcmp(argv[i], "--seed")) seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--only")) only = argv[i + 1];
    if (!std::strcmp(argv[i], "--dump-wrong")) g_dump_dir = argv[i + 1];
    if (!std::strcmp(argv[i], "--dump-invalid")) g_invalid_dir = argv[i + 1];
  }
  cv::setNumThreads(1);  // "one core": OpenCV would otherwise spread some calls over threads
  const CameraCalibration cal = tank_camera(w, h, w / 0.64);  // the view spans 0.64 m across
  if (table) {
    print_artefacts(cal, frames > 0 ? frames : 3000, seed, only, learned_background);
    return 0;
  }
  const Stats s =
      swim(cal, SceneEffects{}, BodyAppearance{}, frames > 0 ? frames : 10000, seed, 2.0 / 60.0);
  print_plain(s, w, h, seed);
  return 0;
}
