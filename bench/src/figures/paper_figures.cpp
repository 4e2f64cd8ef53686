#include "paper_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "plot_support.hpp"

#include "swimbench/optimizer/curvature_field.hpp"
#include "swimbench/optimizer/displacement_gradient_field.hpp"
#include "swimbench/optimizer/swimmer_model.hpp"

namespace swimbench::bench {

using namespace swimbench::optimizer;

using namespace plot;

void efficiency_bars(const std::string& path, const std::vector<std::string>& titles,
                     const std::vector<std::vector<Bar>>& panels) {
  const int pw = 420, ph = 340;
  cv::Mat img(ph + 40, pw * static_cast<int>(panels.size()), CV_8UC3, kWhite);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const int x0 = static_cast<int>(p) * pw + 60, y0 = 50, w = pw - 90, h = ph - 110;
    text(img, titles[p], {x0, 30}, 0.6);
    for (int g = 0; g <= 4; ++g) {
      const int y = y0 + h - g * h / 4;
      cv::line(img, {x0, y}, {x0 + w, y}, kGrid);
      text(img, fmt("%.2f", g / 4.0), {x0 - 40, y + 4}, 0.4);
    }
    const auto& bars = panels[p];
    const int bw = w / static_cast<int>(bars.size());
    for (std::size_t i = 0; i < bars.size(); ++i) {
      const int bh = static_cast<int>(std::clamp(bars[i].value, 0.0, 1.0) * h);
      const cv::Rect r(x0 + static_cast<int>(i) * bw + 6, y0 + h - bh, bw - 12, bh);
      cv::rectangle(img, r, cv::Scalar(180, 120, 40), cv::FILLED);
      text(img, fmt("%.3f", bars[i].raw), {r.x, r.y - 6}, 0.38);
      text(img, bars[i].label, {r.x - 2, y0 + h + 18}, 0.4);
    }
    text(img, "efficiency / best (raw above bars)", {x0, y0 + h + 45}, 0.42);
  }
  save(path, img);
  nlohmann::json data = {{"panels", nlohmann::json::array()}};
  for (std::size_t p = 0; p < panels.size(); ++p) {
    nlohmann::json bars = nlohmann::json::array();
    for (const auto& bar : panels[p])
      bars.push_back({{"swimmer", bar.label}, {"efficiency", bar.raw}, {"of_best", bar.value}});
    data["panels"].push_back({{"title", titles[p]}, {"bars", bars}});
  }
  save_data(path, data);
}

void curvature_fields(const std::string& path, const std::vector<std::string>& titles,
                      const std::vector<GaitFile>& files) {
  std::vector<Eigen::MatrixXd> fields;
  double peak = 1e-12;
  for (const auto& f : files) {
    fields.push_back(curvature_field(f, 100, 100));
    peak = std::max(peak, fields.back().cwiseAbs().maxCoeff());
  }
  const int w = 300, h = 300;
  cv::Mat img(h + 110, (w + 70) * static_cast<int>(files.size()) + 40, CV_8UC3, kWhite);
  for (std::size_t i = 0; i < files.size(); ++i)
    heat_map(img, cv::Rect(60 + static_cast<int>(i) * (w + 70), 40, w, h), fields[i], peak,
             titles[i], "s (tail to head)", "t");
  text(
      img,
      "curvature: red > 0, black < 0, full scale " + fmt("%.2f", peak) + " 1/L; t down, one period",
      {60, h + 95}, 0.45);
  save(path, img);
  nlohmann::json data = {{"rows", "t_k = k / 100"},
                         {"columns", "s_j = j / 99"},
                         {"unit", "1/L"},
                         {"panels", nlohmann::json::array()}};
  for (std::size_t i = 0; i < files.size(); ++i)
    data["panels"].push_back({{"title", titles[i]}, {"curvature", matrix_json(fields[i])}});
  save_data(path, data);
}

void swimmer_snapshots(const std::string& path, const std::vector<std::string>& titles,
                       const std::vector<GaitFile>& files, int segments) {
  const int frames = 8, cw = 130, rh = 150;
  cv::Mat img(rh * static_cast<int>(files.size()) + 30, cw * frames + 150, CV_8UC3, kWhite);
  nlohmann::json data = {{"frame", "the reported frame (conventions.md), L"},
                         {"swimmers", nlohmann::json::array()}};
  for (std::size_t r = 0; r < files.size(); ++r) {
    nlohmann::json snapshots = nlohmann::json::array();
    const auto& f = files[r];
    const SwimmerModel model(f.modes, f.fluid, segments);
    const Gait gait = f.make_gait();
    const Eigen::Vector3d mu = f.fluid.local_metric();
    const int y0 = static_cast<int>(r) * rh + 20;
    text(img, titles[r], {8, y0 + rh / 2}, 0.45);
    for (int k = 0; k < frames; ++k) {
      const double t = static_cast<double>(k) / frames;
      Eigen::VectorXd b(model.mode_count()), bd(model.mode_count());
      gait.sample(t, b.data(), bd.data());
      const auto shape = model.shape(b);
      const Matrix3X v = model.local_velocities(b, bd);
      // Draw in the reported frame, so every snapshot is centred and aligned.
      const SE2 inv = shape.reported_frame.inverse();
      const cv::Point2d centre(150 + k * cw + cw / 2.0, y0 + rh / 2.0);
      const double scale = cw * 0.8;
      auto to_px = [&](const Eigen::Vector2d& p) {
        const Eigen::Vector2d q = inv.act(p);
        return cv::Point(static_cast<int>(centre.x + scale * q.x()),
                         static_cast<int>(centre.y - scale * q.y()));
      };
      nlohmann::json body = nlohmann::json::array(), normal_force = nlohmann::json::array();
      for (int n = 0; n < model.node_count(); ++n) {
        const Eigen::Vector2d q = inv.act(shape.point[n]);
        body.push_back({q.x(), q.y()});
        normal_force.push_back(-mu(1) * v(1, n));
      }
      snapshots.push_back({{"t", t}, {"body", body}, {"normal_force_density", normal_force}});
      for (int n = 0; n < model.node_count(); n += 4) {
        // Fin: the normal drag (low Re) or normal momentum (high Re) density, negated, on the
        // segment.
        const double th = shape.theta_after[n] - shape.reported_frame.theta();
        const double fn = -mu(1) * v(1, n);
        const Eigen::Vector2d normal(-std::sin(th), std::cos(th));
        const cv::Point a = to_px(shape.point[n]);
        const cv::Point tip(a.x + static_cast<int>(25 * fn * normal.x()),
                            a.y - static_cast<int>(25 * fn * normal.y()));
        cv::line(img, a, tip, cv::Scalar(170, 170, 170), 1, cv::LINE_AA);
      }
      for (int n = 0; n + 1 < model.node_count(); ++n)
        cv::line(img, to_px(shape.point[n]), to_px(shape.point[n + 1]), kInk, 2, cv::LINE_AA);
      cv::circle(img, to_px(shape.point.back()), 3, cv::Scalar(40, 40, 220), cv::FILLED,
                 cv::LINE_AA);
      if (r == 0)
        text(img, "t=" + fmt("%.3f", t) + "T", {static_cast<int>(centre.x) - 30, 14}, 0.4);
    }
    data["swimmers"].push_back({{"title", titles[r]}, {"snapshots", snapshots}});
  }
  save(path, img);
  save_data(path, data);
}

void connection_field_map(const std::string& path, const std::string& title, const GaitFile& f,
                          int segments) {
  const SwimmerModel model(f.modes, f.fluid, segments);
  const Gait gait = f.make_gait();
  const int nt = 100;
  const auto grad = displacement_gradient_field(model, gait, Direction::X, nt);
  Eigen::MatrixXd ax(nt, model.node_count()), flux(nt, model.node_count());
  for (int r = 0; r < nt; ++r) {
    Eigen::VectorXd b(model.mode_count()), bd(model.mode_count());
    gait.sample(static_cast<double>(r) / nt, b.data(), bd.data());
    const Matrix3X field = model.connection_field(b);
    for (int n = 0; n < model.node_count(); ++n) {
      double kdot = 0.0;
      for (int i = 0; i < model.mode_count(); ++i)
        kdot += f.modes[i].curvature(model.nodes()[n]) * bd(i);
      ax(r, n) = field(0, n);
      flux(r, n) = field(0, n) * kdot;  // where along the body, and when, forward speed is made
    }
  }
  const int w = 300, h = 280;
  cv::Mat img(h + 110, 3 * (w + 70) + 40, CV_8UC3, kWhite);
  auto scale = [](const Eigen::MatrixXd& m) { return std::max(1e-12, m.cwiseAbs().maxCoeff()); };
  heat_map(img, cv::Rect(50, 40, w, h), ax, scale(ax), "A_x(s, t): local connection", "s", "t");
  heat_map(img, cv::Rect(50 + w + 70, 40, w, h), flux, scale(flux),
           "A_x dkappa/dt: forward speed made", "s", "t");
  heat_map(img, cv::Rect(50 + 2 * (w + 70), 40, w, h), grad.field, scale(grad.field),
           "d(x per cycle)/d kappa(s, t)", "s", "t");
  text(img, title + "   (red > 0, black < 0; right: where bending more raises the displacement)",
       {50, h + 95}, 0.45);
  save(path, img);
  nlohmann::json s_nodes = nlohmann::json::array();
  for (int n = 0; n < model.node_count(); ++n) s_nodes.push_back(model.nodes()[n]);
  save_data(path, {{"title", title},
                   {"rows", "t_k = k / " + std::to_string(nt)},
                   {"s", s_nodes},
                   {"connection_x", matrix_json(ax)},
                   {"forward_speed_made", matrix_json(flux)},
                   {"displacement_gradient", matrix_json(grad.field)}});
}

}  // namespace swimbench::bench
