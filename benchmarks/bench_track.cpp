// Tracking accuracy and speed on rendered frames with known truth (a bench-style command that
// prints a table; not a test):
//   build/release/benchmarks/bench_track [--frames 10000] [--size 640x480] [--seed 1]
// A travelling-wave swimmer (the paper's serpenoid amplitude) circles in the tank; frames carry a
// lighting gradient, vignetting, noise, blur, perspective and lens distortion. Reports the centre
// error (fraction of body length), curvature RMS error (fraction of peak curvature) on the
// interior 90 % and at the ends, displacement-per-cycle error, head-tail flips, invalid frames,
// and tracking time per frame on one core (rendering excluded).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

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

// A camera looking down at a slight tilt with barrel distortion: tank metres centred at the
// image centre, about `ppm` pixels per metre.
CameraCalibration tank_camera(int w, int h, double ppm) {
  LensModel lens;
  lens.distortion = {-0.12, 0.04, 0.0005, -0.0003, 0.0};
  lens.keystone = 0.04;  // the far edge (top) a few percent narrower
  return lens_camera(w, h, ppm, lens);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 10000, w = 640, h = 480;
  unsigned seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--size")) std::sscanf(argv[i + 1], "%dx%d", &w, &h);
    if (!std::strcmp(argv[i], "--seed")) seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
  }
  cv::setNumThreads(1);  // "one core": OpenCV would otherwise spread some calls over threads
  const double fps = 60.0;
  const double ppm = w / 0.64;  // the view spans 0.64 m across whatever the resolution
  const CameraCalibration cal = tank_camera(w, h, ppm);
  SyntheticSwimmer swimmer;
  swimmer.speed = 0.03;
  swimmer.turn_rate = 0.2;
  swimmer.start = {{0.0, -0.15}, 0.0};  // circles about the tank centre
  BodyAppearance body;
  SceneEffects scene;
  TrackerOptions options;
  options.body_length = swimmer.length;
  BodyTracker tracker(cal, options);
  tracker.set_background(render_background(cal, body, scene));
  std::mt19937 rng(seed);

  std::vector<double> centre_err, kappa_interior, kappa_ends, latency_ms;
  std::vector<TrackedFrame> tracked;
  int invalid = 0, flips = 0;
  bool have_last = false;
  cv::Point2d last_head;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    const std::vector<cv::Point2d> truth = swimmer.backbone(t);
    const cv::Mat img = render_frame(cal, truth, body, scene, rng);
    const auto a = std::chrono::steady_clock::now();
    TrackedFrame out = tracker.track(img, f, t);
    const auto b = std::chrono::steady_clock::now();
    latency_ms.push_back(std::chrono::duration<double, std::milli>(b - a).count());
    if (!out.valid) {
      ++invalid;
      tracked.push_back(out);
      continue;
    }
    const std::vector<cv::Point2d> tb = resample_by_arclength(truth, options.points);
    const std::vector<double> tk = swimmer.curvature(t, options.points);  // the wave itself
    const BodyFrame g = body_frame(tb);
    centre_err.push_back(cv::norm(g.centre - out.body.centre) / swimmer.length);
    double peak = 0, se = 0, se_end = 0;
    int n = 0, n_end = 0;
    for (double k : tk) peak = std::max(peak, std::abs(k));
    const int m = options.points;
    for (int i = 0; i < m; ++i) {
      const double e = tk[i] - out.curvature[i];
      const double u = static_cast<double>(i) / (m - 1);
      if (u >= 0.05 && u <= 0.95) {
        se += e * e;
        ++n;
      } else {
        se_end += e * e;
        ++n_end;
      }
    }
    kappa_interior.push_back(std::sqrt(se / n) / peak);
    kappa_ends.push_back(std::sqrt(se_end / n_end) / peak);
    // A flip: the tracked head nearer the true tail than the true head.
    if (cv::norm(out.backbone.back() - tb.front()) < cv::norm(out.backbone.back() - tb.back()))
      ++flips;
    (void)have_last;
    (void)last_head;
    tracked.push_back(out);
  }
  const CycleDisplacement d = displacement_per_cycle(tracked, swimmer.period, 0.0, 2.0 / fps);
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
  const double disp_err = std::hypot(d.x - tx, d.y - ty) / std::hypot(tx, ty);
  double total_ms = 0;
  for (double l : latency_ms) total_ms += l;
  std::printf("| %dx%d, %d frames, seed %u | value | target |\n|---|---|---|\n", w, h, frames,
              seed);
  std::printf(
      "| centre error, median / p99 (fraction of L) | %.3f %% / %.3f %% | median <= 0.2 %% |\n",
      100 * percentile(centre_err, 50), 100 * percentile(centre_err, 99));
  std::printf(
      "| curvature RMS error, interior 90 %% (fraction of peak), median / p99 | %.2f %% / %.2f %% "
      "| <= 5 %% |\n",
      100 * percentile(kappa_interior, 50), 100 * percentile(kappa_interior, 99));
  std::printf("| curvature RMS error, end 5 %% each side, median | %.1f %% | reported |\n",
              100 * percentile(kappa_ends, 50));
  std::printf("| displacement per cycle error (%d cycles) | %.2f %% | <= 1 %% |\n", d.cycles,
              100 * disp_err);
  std::printf("| head-tail flips | %d | 0 |\n", flips);
  std::printf("| invalid frames | %d | 0 |\n", invalid);
  std::printf("| tracking time per frame, median / p99 | %.2f / %.2f ms | |\n",
              percentile(latency_ms, 50), percentile(latency_ms, 99));
  std::printf("| throughput, one core | %.0f frames/s | 640x480 >= 300, 1280x1024 >= 100 |\n",
              1000.0 * static_cast<double>(latency_ms.size()) / total_ms);
  return 0;
}
