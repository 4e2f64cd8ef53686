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

namespace {

// Fixed-point polygon vertices shifted into a region of interest.
std::vector<cv::Point> to_fixed_in(const std::vector<cv::Point2f>& px, cv::Point origin) {
  std::vector<cv::Point> out = to_fixed(px);
  for (auto& p : out) p -= origin * static_cast<int>(kScale);
  return out;
}

void fill_in(cv::Mat& img, const std::vector<cv::Point2f>& px, cv::Point origin, double level) {
  const std::vector<cv::Point> fixed = to_fixed_in(px, origin);
  const cv::Point* pts = fixed.data();
  const int count = static_cast<int>(fixed.size());
  cv::fillPoly(img, &pts, &count, 1, cv::Scalar(level), cv::LINE_AA, kShift);
}

std::vector<cv::Point2d> ring(cv::Point2d centre, double radius) {
  std::vector<cv::Point2d> r;
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * CV_PI * k / 48;
    r.push_back(centre + cv::Point2d(std::cos(a), std::sin(a)) * radius);
  }
  return r;
}

cv::Point2d marker_centre(const std::vector<cv::Point2d>& backbone, double offset) {
  double remaining = offset;
  for (std::size_t i = backbone.size() - 1; i > 0; --i) {
    const double seg = cv::norm(backbone[i] - backbone[i - 1]);
    if (remaining <= seg) return backbone[i] + (backbone[i - 1] - backbone[i]) * (remaining / seg);
    remaining -= seg;
  }
  return backbone.front();
}

}  // namespace

FrameRenderer::FrameRenderer(const CameraCalibration& cal, const BodyAppearance& body,
                             const SceneEffects& scene, std::uint32_t seed, int noise_images)
    : cal_(cal), body_(body), scene_(scene), rng_(seed) {
  background_ = background_levels(cal, body, scene);
  if (scene.blur_sigma > 0)
    cv::GaussianBlur(background_, background_, cv::Size(0, 0), scene.blur_sigma);
  if (scene.noise_sigma > 0) {
    // A bank of noise images a little larger than the frame, read at random offsets: fresh-looking
    // noise every frame without drawing 300k Gaussian numbers each time.
    cv::theRNG().state = rng_();
    for (int i = 0; i < noise_images; ++i) {
      cv::Mat n(cal.image_height + kNoisePad, cal.image_width + kNoisePad, CV_32F);
      cv::randn(n, 0.0, scene.noise_sigma);
      noise_.push_back(n);
    }
  }
}

cv::Mat FrameRenderer::render(const std::vector<cv::Point2d>& backbone) {
  cv::Mat img = background_.clone();
  const double base = body_.dark_body ? body_.background_level : body_.body_level;
  const double body_level = body_.dark_body ? body_.body_level : body_.background_level;
  const double marker_level = body_.dark_body ? body_.marker_level : body_.body_level * 0.5;
  // Everything drawn, in pixels; the drawing and the blur happen only in their bounding box.
  std::vector<std::pair<std::vector<cv::Point2f>, int>>
      shapes;  // 0 body, 1 marker, 2 spot, 3 occluder
  if (backbone.size() >= 2) {
    shapes.emplace_back(cal_.tank_to_pixels(outline(backbone, body_.max_half_width)), 0);
    for (const auto& other : scene_.other_bodies) {
      shapes.emplace_back(cal_.tank_to_pixels(outline(other, body_.max_half_width)), 0);
    }
    if (scene_.show_marker) {
      shapes.emplace_back(cal_.tank_to_pixels(ring(marker_centre(backbone, body_.marker_offset),
                                                   body_.marker_radius)),
                          1);
    }
  }
  for (const auto& spot : scene_.bright_spots) {
    shapes.emplace_back(cal_.tank_to_pixels(ring(spot, scene_.bright_spot_radius)), 2);
  }
  for (const auto& r : scene_.occluders) {
    shapes.emplace_back(
        cal_.tank_to_pixels({r.tl(), {r.x + r.width, r.y}, r.br(), {r.x, r.y + r.height}}), 3);
  }
  const cv::Rect frame(0, 0, img.cols, img.rows);
  cv::Rect roi;
  for (const auto& [px, kind] : shapes) {
    const cv::Rect b = cv::boundingRect(px);
    roi = roi.area() == 0 ? b : (roi | b);
  }
  const int margin = 3 + static_cast<int>(std::ceil(4 * scene_.blur_sigma));
  roi = cv::Rect(roi.x - margin, roi.y - margin, roi.width + 2 * margin, roi.height + 2 * margin) &
        frame;
  if (roi.area() > 0) {
    const cv::Point o = roi.tl();
    cv::Mat layer = cv::Mat::zeros(roi.size(), CV_32F);
    cv::Mat unit(roi.size(), CV_32F);
    for (const auto& [px, kind] : shapes) {
      if (kind == 0) {
        fill_in(layer, px, o, body_level - base);
        continue;
      }
      unit.setTo(0);
      fill_in(unit, px, o, 1.0);
      if (kind == 1) {
        // The marker replaces the body inside its disk (its antialiased edge blends the two).
        layer = layer.mul(1.0 - unit) + unit * (marker_level - base);
      } else if (kind == 2) {
        layer += unit * (body_.dark_body ? 60.0 : -30.0);
      } else {
        layer = layer.mul(1.0 - unit);
      }
    }
    // The lighting applies to the body too: the layer is an offset from the background.
    cv::Mat unblurred = background_levels_roi(roi) + layer;
    if (scene_.blur_sigma > 0)
      cv::GaussianBlur(unblurred, unblurred, cv::Size(0, 0), scene_.blur_sigma, 0,
                       cv::BORDER_REPLICATE);
    // Keep the pre-blurred background outside the margin where the blur has no body to spread.
    unblurred.copyTo(img(roi));
  }
  if (!noise_.empty()) {
    const cv::Mat& n = noise_[rng_() % noise_.size()];
    const int dx = static_cast<int>(rng_() % kNoisePad), dy = static_cast<int>(rng_() % kNoisePad);
    img += n(cv::Rect(dx, dy, img.cols, img.rows));
  }
  cv::Mat out;
  img.convertTo(out, CV_8U);
  return out;
}

cv::Mat FrameRenderer::background_levels_roi(const cv::Rect& roi) {
  if (unblurred_background_.empty()) unblurred_background_ = background_levels(cal_, body_, scene_);
  return unblurred_background_(roi);
}

cv::Mat render_frame(const CameraCalibration& cal, const std::vector<cv::Point2d>& backbone,
                     const BodyAppearance& body, const SceneEffects& scene, std::mt19937& rng) {
  FrameRenderer renderer(cal, body, scene, static_cast<std::uint32_t>(rng()), 1);
  return renderer.render(backbone);
}

}  // namespace swimbench::vision
