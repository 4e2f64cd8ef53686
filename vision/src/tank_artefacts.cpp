#include "swimbench/vision/tank_artefacts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace swimbench::vision {

bool TankArtefacts::any() const {
  return caustics > 0 || uneven_lighting > 0 || !glare.empty() || bubbles > 0 || tether ||
         contrast != 1.0 || motion_blur > 0;
}

namespace {

// A periodic network of bright thin lines: the zero crossings of a sum of plane waves whose
// wave numbers are whole multiples of the tile's, so the tile repeats without a seam.
cv::Mat caustic_tile(int w, int h, double cell_px, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(0, 2 * CV_PI), phase(0, 2 * CV_PI);
  const int waves = 10;
  std::vector<std::array<double, 3>> k;  // kx, ky (radians per pixel), phase
  for (int i = 0; i < waves; ++i) {
    const double a = angle(rng);
    const double kx = std::round(std::cos(a) * w / cell_px) * 2 * CV_PI / w;
    const double ky = std::round(std::sin(a) * h / cell_px) * 2 * CV_PI / h;
    k.push_back({kx, ky, phase(rng)});
  }
  cv::Mat tile(h, w, CV_32F);
  for (int y = 0; y < h; ++y) {
    float* row = tile.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      double n = 0;
      for (const auto& q : k) n += std::cos(q[0] * x + q[1] * y + q[2]);
      n /= std::sqrt(waves / 2.0);                          // unit variance
      row[x] = static_cast<float>(std::exp(-4.0 * n * n));  // bright where n crosses zero
    }
  }
  cv::Mat twice;
  cv::repeat(tile, 2, 2, twice);
  return twice;
}

cv::Rect2d seen_region(const CameraCalibration& cal) {
  const float w = static_cast<float>(cal.image_width), h = static_cast<float>(cal.image_height);
  const auto c = cal.pixels_to_tank({{0, 0}, {w, 0}, {w, h}, {0, h}});
  double x0 = c[0].x, x1 = c[0].x, y0 = c[0].y, y1 = c[0].y;
  for (const auto& p : c) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

TankArtefactField::TankArtefactField(const CameraCalibration& cal, const TankArtefacts& a)
    : cal_(cal), a_(a), view_(seen_region(cal)) {
  std::mt19937 rng(a.seed);
  const double ppm = 1.0 / cal.metres_per_pixel();
  if (a.caustics > 0)
    for (auto& layer : caustic_)
      layer = caustic_tile(cal.image_width, cal.image_height, a.caustic_cell * ppm, rng);
  if (a.uneven_lighting > 0) {
    lighting_ = cv::Mat::zeros(cal.image_height, cal.image_width, CV_32F);
    std::uniform_real_distribution<double> ux(0, cal.image_width), uy(0, cal.image_height);
    for (int i = 0; i < 4; ++i) {
      const cv::Point2d c(ux(rng), uy(rng));
      const double sigma = 0.35 * cal.image_width, sign = i % 2 ? -1.0 : 1.0;
      for (int y = 0; y < lighting_.rows; ++y) {
        float* row = lighting_.ptr<float>(y);
        for (int x = 0; x < lighting_.cols; ++x) {
          const double r2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
          row[x] +=
              static_cast<float>(sign * a.uneven_lighting * std::exp(-r2 / (2 * sigma * sigma)));
        }
      }
    }
  }
  std::uniform_real_distribution<double> bx(view_.x, view_.x + view_.width),
      by(view_.y, view_.y + view_.height);
  for (int i = 0; i < a.bubbles; ++i) bubble_start_.emplace_back(bx(rng), by(rng));
}

void TankArtefactField::add_lighting(cv::Mat& levels) const {
  if (!lighting_.empty()) levels += lighting_;
}

void TankArtefactField::add_moving_light(cv::Mat& levels, double t) const {
  const int w = levels.cols, h = levels.rows;
  if (!caustic_[0].empty()) {
    const double shift = a_.caustic_speed * t / cal_.metres_per_pixel();
    auto window = [&](const cv::Mat& layer, double dx, double dy) {
      const int x = ((static_cast<int>(std::lround(dx)) % w) + w) % w;
      const int y = ((static_cast<int>(std::lround(dy)) % h) + h) % h;
      return layer(cv::Rect(x, y, w, h));
    };
    levels += (window(caustic_[0], shift, 0.6 * shift) + window(caustic_[1], -0.7 * shift, shift)) *
              (0.5 * a_.caustics);
  }
  if (a_.glare.empty()) return;
  std::vector<cv::Point2d> centres;
  for (const auto& g : a_.glare)
    centres.push_back(g.centre + g.sweep * std::sin(2 * CV_PI * t / g.period_s));
  const std::vector<cv::Point2f> px = cal_.tank_to_pixels(centres);
  for (std::size_t i = 0; i < px.size(); ++i) {
    const double r = a_.glare[i].radius / cal_.metres_per_pixel();
    const cv::Rect box =
        cv::Rect(static_cast<int>(px[i].x - 2 * r), static_cast<int>(px[i].y - 2 * r),
                 static_cast<int>(4 * r) + 1, static_cast<int>(4 * r) + 1) &
        cv::Rect(0, 0, w, h);
    for (int y = box.y; y < box.br().y; ++y) {
      float* row = levels.ptr<float>(y);
      for (int x = box.x; x < box.br().x; ++x) {
        const double dx = x - static_cast<double>(px[i].x), dy = y - static_cast<double>(px[i].y);
        const double q = (dx * dx + dy * dy) / (r * r);
        row[x] += static_cast<float>(a_.glare[i].level * std::exp(-q * q));  // flat top
      }
    }
  }
}

std::vector<cv::Point2d> TankArtefactField::bubbles(double t) const {
  std::vector<cv::Point2d> out;
  for (std::size_t i = 0; i < bubble_start_.size(); ++i) {
    const cv::Point2d& s = bubble_start_[i];
    const double y = view_.y + std::fmod(s.y - view_.y + a_.bubble_rise * t, view_.height);
    const double x = s.x + 0.005 * std::sin(3.0 * t + static_cast<double>(i));  // a wobble
    out.emplace_back(x, y);
  }
  return out;
}

std::vector<cv::Point2d> TankArtefactField::tether(const std::vector<cv::Point2d>& b) const {
  if (b.size() < 2) return {};
  const double at = std::clamp(a_.tether_attach, 0.0, 1.0) * static_cast<double>(b.size() - 1);
  const std::size_t i = std::min(b.size() - 2, static_cast<std::size_t>(at));
  const cv::Point2d p = b[i] + (b[i + 1] - b[i]) * (at - static_cast<double>(i));
  // Only the part in (and just around) the view is drawn: the lens model is not meant for
  // points far outside the picture.
  const cv::Rect2d near(view_.x - 0.05 * view_.width, view_.y - 0.05 * view_.height,
                        1.1 * view_.width, 1.1 * view_.height);
  cv::Point2d end = a_.tether_anchor;
  for (int k = 0; k < 40 && !near.contains(end); ++k) end = p + (end - p) * 0.9;
  const cv::Point2d d = end - p;
  const double len = std::hypot(d.x, d.y);
  if (len <= 0) return {};
  const cv::Point2d n(-d.y / len * a_.tether_width / 2, d.x / len * a_.tether_width / 2);
  const int pieces = 24;  // straight in the tank, curved by the lens
  std::vector<cv::Point2d> poly;
  for (int k = 0; k <= pieces; ++k) poly.push_back(p + d * (double(k) / pieces) + n);
  for (int k = pieces; k >= 0; --k) poly.push_back(p + d * (double(k) / pieces) - n);
  return poly;
}

}  // namespace swimbench::vision
