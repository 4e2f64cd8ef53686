#include "swimbench/vision/frame_renderer.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace swimbench::vision {
namespace {

constexpr int kShift = 4;  // fillPoly's fractional bits: 1/16 pixel vertex precision
constexpr double kScale = 1 << kShift;

std::vector<cv::Point> to_fixed(const std::vector<cv::Point2f>& px) {
  std::vector<cv::Point> out;
  out.reserve(px.size());
  for (const auto& p : px) {
    out.emplace_back(static_cast<int>(std::lround(p.x * kScale)),
                     static_cast<int>(std::lround(p.y * kScale)));
  }
  return out;
}

// The body outline in tank metres: left side tail to head, right side head to tail.
std::vector<cv::Point2d> outline(const std::vector<cv::Point2d>& b, double max_half_width) {
  const std::size_t n = b.size();
  std::vector<cv::Point2d> left, right;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d d = b[std::min(i + 1, n - 1)] - b[i == 0 ? 0 : i - 1];
    const double len = std::hypot(d.x, d.y);
    const cv::Point2d normal(-d.y / len, d.x / len);
    const double w =
        max_half_width * half_width_fraction(static_cast<double>(i) / static_cast<double>(n - 1));
    left.push_back(b[i] + normal * w);
    right.push_back(b[i] - normal * w);
  }
  std::vector<cv::Point2d> poly = left;
  poly.insert(poly.end(), right.rbegin(), right.rend());
  return poly;
}

void fill_tank_polygon(cv::Mat& img, const CameraCalibration& cal,
                       const std::vector<cv::Point2d>& poly, double level) {
  const std::vector<cv::Point> px = to_fixed(cal.tank_to_pixels(poly));
  const cv::Point* pts = px.data();
  const int count = static_cast<int>(px.size());
  cv::fillPoly(img, &pts, &count, 1, cv::Scalar(level), cv::LINE_AA, kShift);
}

void fill_tank_disk(cv::Mat& img, const CameraCalibration& cal, cv::Point2d centre, double radius,
                    double level) {
  std::vector<cv::Point2d> ring;
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * CV_PI * k / 48;
    ring.push_back(centre + cv::Point2d(std::cos(a), std::sin(a)) * radius);
  }
  fill_tank_polygon(img, cal, ring, level);
}

}  // namespace

cv::Mat background_levels(const CameraCalibration& cal, const BodyAppearance& body,
                          const SceneEffects& scene);

double half_width_fraction(double u) {
  u = std::clamp(u, 0.0, 1.0);
  // A streamlined profile: zero at both tips, maximum 1 at u = 0.7.
  const double a = 0.7;
  return u <= a ? std::sqrt(u / a) : std::sqrt((1 - u) / (1 - a));
}

cv::Mat background_levels(const CameraCalibration& cal, const BodyAppearance& body,
                          const SceneEffects& scene) {
  const int w = cal.image_width, h = cal.image_height;
  cv::Mat bg(h, w, CV_32F);
  const double base = body.dark_body ? body.background_level : body.body_level;
  for (int y = 0; y < h; ++y) {
    float* row = bg.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const double gx = (static_cast<double>(x) / w - 0.5) * scene.gradient;
      const double rx = (static_cast<double>(x) / w - 0.5) * 2,
                   ry = (static_cast<double>(y) / h - 0.5) * 2;
      row[x] = static_cast<float>(base + gx - scene.vignette * 0.5 * (rx * rx + ry * ry));
    }
  }
  return bg;
}

cv::Mat render_background(const CameraCalibration& cal, const BodyAppearance& body,
                          const SceneEffects& scene) {
  cv::Mat out;
  cv::Mat bg = background_levels(cal, body, scene);
  if (scene.blur_sigma > 0) cv::GaussianBlur(bg, bg, cv::Size(0, 0), scene.blur_sigma);
  bg.convertTo(out, CV_8U);
  return out;
}

cv::Mat render_frame(const CameraCalibration& cal, const std::vector<cv::Point2d>& backbone,
                     const BodyAppearance& body, const SceneEffects& scene, std::mt19937& rng) {
  cv::Mat img = background_levels(cal, body, scene);
  const double body_level = body.dark_body ? body.body_level : body.background_level;
  const double marker_level = body.dark_body ? body.marker_level : body.body_level * 0.5;
  // Drawn as offsets from the background so the lighting gradient also lights the body.
  cv::Mat layer = cv::Mat::zeros(img.size(), CV_32F);
  const double base = body.dark_body ? body.background_level : body.body_level;
  if (backbone.size() >= 2) {
    fill_tank_polygon(layer, cal, outline(backbone, body.max_half_width), body_level - base);
    for (const auto& other : scene.other_bodies) {
      fill_tank_polygon(layer, cal, outline(other, body.max_half_width), body_level - base);
    }
    if (scene.show_marker) {
      // The marker sits on the backbone `marker_offset` from the head end.
      double remaining = body.marker_offset;
      cv::Point2d at = backbone.back();
      for (std::size_t i = backbone.size() - 1; i > 0; --i) {
        const double seg = cv::norm(backbone[i] - backbone[i - 1]);
        if (remaining <= seg) {
          at = backbone[i] + (backbone[i - 1] - backbone[i]) * (remaining / seg);
          break;
        }
        remaining -= seg;
      }
      cv::Mat disk = cv::Mat::zeros(img.size(), CV_32F);
      fill_tank_disk(disk, cal, at, body.marker_radius, 1.0);
      // Replace the body by the marker inside the disk (antialiased edge blends the two).
      layer = layer.mul(1.0 - disk) + disk * (marker_level - base);
    }
  }
  for (const auto& spot : scene.bright_spots) {
    cv::Mat disk = cv::Mat::zeros(img.size(), CV_32F);
    fill_tank_disk(disk, cal, spot, scene.bright_spot_radius, 1.0);
    layer += disk * (body.dark_body ? 60.0 : -30.0);
  }
  for (const auto& r : scene.occluders) {
    const std::vector<cv::Point2d> box = {
        r.tl(), {r.x + r.width, r.y}, r.br(), {r.x, r.y + r.height}};
    cv::Mat mask = cv::Mat::zeros(img.size(), CV_32F);
    fill_tank_polygon(mask, cal, box, 1.0);
    layer = layer.mul(1.0 - mask);
  }
  img += layer;
  if (scene.blur_sigma > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), scene.blur_sigma);
  if (scene.noise_sigma > 0) {
    cv::Mat noise(img.size(), CV_32F);
    cv::theRNG().state = rng();
    cv::randn(noise, 0.0, scene.noise_sigma);
    img += noise;
  }
  cv::Mat out;
  img.convertTo(out, CV_8U);
  return out;
}

}  // namespace swimbench::vision
