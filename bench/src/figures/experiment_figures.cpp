#include "experiment_figures.hpp"

#include <cmath>
#include <limits>

#include "plot_support.hpp"
#include "swimbench/bench/trial/objective.hpp"

namespace swimbench::bench {

using namespace plot;

namespace {

const cv::Scalar kOpenLoop(180, 90, 20), kIdentify(150, 150, 150), kRefit(60, 160, 40),
    kRefine(30, 130, 240), kGrade(160, 40, 160), kInvalid(40, 40, 220);

cv::Scalar colour_of(TrialKind kind) {
  if (kind == TrialKind::kOpenLoop) return kOpenLoop;
  if (kind == TrialKind::kIdentify) return kIdentify;
  if (kind == TrialKind::kModelRefit) return kRefit;
  if (kind == TrialKind::kPlantOptimum) return kGrade;
  return kRefine;
}

// A plot area with linear axes and tick labels.
struct Axes {
  cv::Rect area;
  double x0, x1, y0, y1;
  cv::Point at(double x, double y) const {
    return {
        area.x + static_cast<int>(std::lround((x - x0) / (x1 - x0) * area.width)),
        area.y + area.height - static_cast<int>(std::lround((y - y0) / (y1 - y0) * area.height))};
  }
  void draw(cv::Mat& img, const std::string& xlabel, const std::string& ylabel,
            const char* xfmt = "%.0f", const char* yfmt = "%.3f") const {
    for (int i = 0; i <= 4; ++i) {
      const double y = y0 + (y1 - y0) * i / 4, x = x0 + (x1 - x0) * i / 4;
      cv::line(img, at(x0, y), at(x1, y), kGrid);
      text(img, fmt(yfmt, y), {area.x - 62, at(x0, y).y + 4}, 0.4);
      text(img, fmt(xfmt, x), {at(x, y0).x - 10, area.y + area.height + 16}, 0.4);
    }
    cv::rectangle(img, area, kInk);
    text(img, xlabel, {area.x + area.width / 2 - 40, area.y + area.height + 36}, 0.45);
    text(img, ylabel, {area.x - 62, area.y - 10}, 0.45);
  }
};

void legend(cv::Mat& img, cv::Point at,
            const std::vector<std::pair<std::string, cv::Scalar>>& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const cv::Point p = at + cv::Point(0, static_cast<int>(18 * i));
    cv::circle(img, p, 5, rows[i].second, cv::FILLED, cv::LINE_AA);
    text(img, rows[i].first, p + cv::Point(10, 5), 0.42);
  }
}

const std::vector<std::pair<std::string, cv::Scalar>> kKinds = {{"open loop", kOpenLoop},
                                                                {"identification", kIdentify},
                                                                {"re-optimised", kRefit},
                                                                {"measured step", kRefine},
                                                                {"plant optimum", kGrade}};

void dashed(cv::Mat& img, cv::Point a, cv::Point b, cv::Scalar c) {
  const double len = cv::norm(b - a);
  for (double s = 0; s < len; s += 12) {
    const double e = std::min(len, s + 7);
    cv::line(img, a + (b - a) * (s / len), a + (b - a) * (e / len), c, 1, cv::LINE_AA);
  }
}

}  // namespace

void learning_curve(const std::string& path, const std::vector<StoredTrial>& trials, double sign,
                    double plant_optimum) {
  cv::Mat img(440, 800, CV_8UC3, kWhite);
  double lo = 0.0, hi = 0.0;
  double open_loop = std::nan("");
  for (const auto& t : trials)
    if (t.valid) {
      hi = std::max(hi, sign * t.efficiency);
      lo = std::min(lo, sign * t.efficiency);
      if (t.kind == TrialKind::kOpenLoop) open_loop = sign * t.efficiency;
    }
  if (std::isfinite(plant_optimum)) hi = std::max(hi, sign * plant_optimum);
  hi = hi > lo ? hi * 1.1 : 1.0;
  const Axes ax{{80, 60, 500, 320}, 0.5, static_cast<double>(trials.size()) + 0.5, lo, hi};
  ax.draw(img, "trial", "measured efficiency (direction of travel)");
  double best = -std::numeric_limits<double>::infinity();
  cv::Point last(-1, -1);
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& t : trials) {
    const double x = t.index + 1;
    rows.push_back({{"trial", t.index},
                    {"kind", describe(t.kind)},
                    {"valid", t.valid},
                    {"efficiency_along_travel", sign * t.efficiency},
                    {"best_so_far", nullptr}});
    if (!t.valid) {
      const cv::Point p = ax.at(x, lo);
      cv::drawMarker(img, p + cv::Point(0, -8), kInvalid, cv::MARKER_TILTED_CROSS, 12, 2);
      continue;
    }
    const double v = sign * t.efficiency;
    cv::circle(img, ax.at(x, v), 5, colour_of(t.kind), cv::FILLED, cv::LINE_AA);
    if (t.kind == TrialKind::kPlantOptimum) continue;
    best = std::max(best, v);
    rows.back()["best_so_far"] = best;
    const cv::Point p = ax.at(x, best);
    if (last.x >= 0) {
      cv::line(img, last, {p.x, last.y}, kInk, 2, cv::LINE_AA);
      cv::line(img, {p.x, last.y}, p, kInk, 2, cv::LINE_AA);
    }
    last = p;
  }
  if (std::isfinite(open_loop))
    dashed(img, ax.at(ax.x0, open_loop), ax.at(ax.x1, open_loop), kOpenLoop);
  if (std::isfinite(plant_optimum)) {
    dashed(img, ax.at(ax.x0, sign * plant_optimum), ax.at(ax.x1, sign * plant_optimum), kGrade);
    dashed(img, ax.at(ax.x0, kTargetOfPlantOptimum * sign * plant_optimum),
           ax.at(ax.x1, kTargetOfPlantOptimum * sign * plant_optimum), kGrid);
  }
  text(img, "Learning curve: best so far (black) and every trial", {80, 24}, 0.55);
  auto keys = kKinds;
  keys.push_back({"invalid (x)", kInvalid});
  legend(img, {600, 60}, keys);
  text(img, "dashed lines: open loop,", {600, 190}, 0.4);
  text(img, "plant optimum and", {600, 206}, 0.4);
  text(img, "95 % of it (grey)", {600, 222}, 0.4);
  save(path, img);
  save_data(path, {{"trials", rows},
                   {"open_loop", open_loop},
                   {"plant_optimum", sign * plant_optimum},
                   {"target_fraction_of_plant_optimum", kTargetOfPlantOptimum}});
}

void measured_against_predicted(const std::string& path, const std::vector<StoredTrial>& trials) {
  cv::Mat img(450, 600, CV_8UC3, kWhite);
  double lo = 0.0, hi = 0.0;
  for (const auto& t : trials)
    if (t.valid && std::isfinite(t.predicted_efficiency)) {
      for (double v : {t.efficiency, t.predicted_efficiency}) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  const double pad = 0.08 * (hi - lo + 1e-9);
  const Axes ax{{80, 60, 320, 320}, lo - pad, hi + pad, lo - pad, hi + pad};
  ax.draw(img, "predicted by the model", "measured", "%.2f", "%.2f");
  dashed(img, ax.at(ax.x0, ax.y0), ax.at(ax.x1, ax.y1), kInk);
  for (const auto& t : trials)
    if (t.valid && std::isfinite(t.predicted_efficiency))
      cv::circle(img, ax.at(t.predicted_efficiency, t.efficiency), 5, colour_of(t.kind), cv::FILLED,
                 cv::LINE_AA);
  text(img, "Measured against predicted efficiency", {80, 24}, 0.55);
  legend(img, {420, 60}, kKinds);
  text(img, "dashed line:", {420, 170}, 0.4);
  text(img, "measured = predicted", {420, 186}, 0.4);
  save(path, img);
  nlohmann::json points = nlohmann::json::array();
  for (const auto& t : trials)
    if (t.valid && std::isfinite(t.predicted_efficiency))
      points.push_back({{"trial", t.index},
                        {"kind", describe(t.kind)},
                        {"predicted", t.predicted_efficiency},
                        {"measured", t.efficiency}});
  save_data(path, {{"points", points}});
}

void field_panels(const std::string& path, const std::vector<FieldPanel>& panels) {
  const int w = 300, h = 220, cols = 2;
  const int rows = static_cast<int>((panels.size() + 1) / 2);
  cv::Mat img(60 + rows * (h + 70), 60 + cols * (w + 60) + 90, CV_8UC3, kWhite);
  double scale = 1e-9;
  for (const auto& p : panels)
    if (p.field.size() > 0) scale = std::max(scale, p.field.cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    const cv::Rect area(60 + c * (w + 60), 50 + r * (h + 70), w, h);
    if (panels[i].field.size() == 0) {
      cv::rectangle(img, area, kGrid);
      text(img, panels[i].title + ": none", {area.x, area.y - 8}, 0.5);
      continue;
    }
    // Rows of the image run over s (tail at the bottom), columns over the phase.
    heat_map(img, area, panels[i].field.transpose().colwise().reverse(), scale, panels[i].title,
             "phase of the cycle", "s");
  }
  const int bx = img.cols - 70;
  for (int y = 0; y < 200; ++y) {
    const double v = 1.0 - 2.0 * y / 199.0;
    cv::line(img, {bx, 50 + y}, {bx + 16, 50 + y}, cv::Scalar(diverging(v)));
  }
  cv::rectangle(img, {bx, 50, 17, 200}, kInk);
  text(img, fmt("%+.1f", scale), {bx - 10, 44}, 0.4);
  text(img, fmt("%+.1f", -scale), {bx - 10, 266}, 0.4);
  text(img, "1/L", {bx - 2, 284}, 0.4);
  text(img, "Curvature kappa(s, phase): what the host commanded and what the camera measured",
       {20, 22}, 0.5);
  save(path, img);
  nlohmann::json data = {{"rows", "phase of the cycle"},
                         {"columns", "s, tail (0) to head (1)"},
                         {"unit", "1/L"},
                         {"panels", nlohmann::json::array()}};
  for (const auto& p : panels)
    data["panels"].push_back({{"title", p.title}, {"curvature", matrix_json(p.field)}});
  save_data(path, data);
}

void trajectories(const std::string& path, const Tank& tank,
                  const std::vector<TrajectoryTrace>& traces) {
  const double ppm = 600.0 / (tank.x_max - tank.x_min);
  const int w = 600, h = static_cast<int>(std::lround((tank.y_max - tank.y_min) * ppm));
  cv::Mat img(h + 90 + 18 * static_cast<int>(traces.size()), w + 80, CV_8UC3, kWhite);
  const cv::Rect area(40, 50, w, h);
  auto at = [&](double x, double y) {
    return cv::Point(area.x + static_cast<int>(std::lround((x - tank.x_min) * ppm)),
                     area.y + static_cast<int>(std::lround((tank.y_max - y) * ppm)));
  };
  cv::rectangle(img, area, cv::Scalar(235, 215, 190), cv::FILLED);
  cv::rectangle(img, area, kInk, 2);
  const cv::Scalar colours[] = {kOpenLoop, kRefine, kGrade, kRefit, kIdentify};
  std::vector<std::pair<std::string, cv::Scalar>> keys;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const cv::Scalar c = colours[i % 5];
    keys.push_back({traces[i].label, c});
    for (std::size_t k = 1; k < traces[i].points.size(); ++k) {
      const auto& a = traces[i].points[k - 1];
      const auto& b = traces[i].points[k];
      cv::line(img, at(a[1], a[2]), at(b[1], b[2]), c, 2, cv::LINE_AA);
    }
    if (!traces[i].points.empty()) {
      const auto& e = traces[i].points.back();
      cv::circle(img, at(e[1], e[2]), 5, c, cv::FILLED, cv::LINE_AA);
    }
  }
  cv::line(img, at(tank.x_min + 0.05, tank.y_min + 0.05), at(tank.x_min + 0.15, tank.y_min + 0.05),
           kInk, 2);
  text(img, "0.1 m", at(tank.x_min + 0.05, tank.y_min + 0.07), 0.4);
  text(img, "Tracked centre over the measured cycles (dot: the end), tank seen from above",
       {20, 24}, 0.5);
  legend(img, {50, h + 75}, keys);
  save(path, img);
  nlohmann::json data = {
      {"tank_m", {{"x", {tank.x_min, tank.x_max}}, {"y", {tank.y_min, tank.y_max}}}},
      {"traces", nlohmann::json::array()}};
  for (const auto& tr : traces) {
    nlohmann::json t = nlohmann::json::array(), x = t, y = t;
    for (const auto& q : tr.points) {
      t.push_back(q[0]);
      x.push_back(q[1]);
      y.push_back(q[2]);
    }
    data["traces"].push_back({{"label", tr.label}, {"t_s", t}, {"x_m", x}, {"y_m", y}});
  }
  save_data(path, data);
}

}  // namespace swimbench::bench
