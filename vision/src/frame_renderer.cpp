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
  if (scene.tank.uneven_lighting > 0) {
    TankArtefacts still = scene.tank;  // the lighting alone: no caustic layers to make
    still.caustics = 0;
    still.bubbles = 0;
    TankArtefactField(cal, still).add_lighting(bg);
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
  if (scene.tank.any()) field_.emplace(cal, scene.tank);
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

// What moves with the body, in pixels: the body (and other bodies, the tether) and its marker.
std::vector<FrameRenderer::Shape> FrameRenderer::moving_shapes(
    const std::vector<cv::Point2d>& backbone) const {
  std::vector<Shape> shapes;
  if (backbone.size() < 2) return shapes;
  shapes.push_back({cal_.tank_to_pixels(outline(backbone, body_.max_half_width)), 0});
  for (const auto& other : scene_.other_bodies)
    shapes.push_back({cal_.tank_to_pixels(outline(other, body_.max_half_width)), 0});
  if (field_ && scene_.tank.tether) {
    const auto line = field_->tether(backbone);
    if (!line.empty()) shapes.push_back({cal_.tank_to_pixels(line), 0});
  }
  if (scene_.show_marker)
    shapes.push_back({cal_.tank_to_pixels(
                          ring(marker_centre(backbone, body_.marker_offset), body_.marker_radius)),
                      1});
  return shapes;
}

// Draws `shapes` into `layer` (an offset from the background, float) with `weight` (motion blur
// averages several positions). Moving shapes (body, marker) first, then what lies over them.
void FrameRenderer::draw(cv::Mat& layer, const std::vector<Shape>& shapes, cv::Point o,
                         double weight, bool moving) const {
  const double base = body_.dark_body ? body_.background_level : body_.body_level;
  const double c = scene_.tank.contrast;
  const double body_level =
      c * ((body_.dark_body ? body_.body_level : body_.background_level) - base);
  const double marker_level =
      c * ((body_.dark_body ? body_.marker_level : body_.body_level * 0.5) - base);
  cv::Mat unit(layer.size(), CV_32F), part;
  if (moving) part = cv::Mat::zeros(layer.size(), CV_32F);
  cv::Mat& target = moving ? part : layer;
  for (const auto& s : shapes) {
    if (s.kind == 0) {
      fill_in(target, s.px, o, body_level);
      continue;
    }
    unit.setTo(0);
    fill_in(unit, s.px, o, 1.0);
    if (s.kind == 1) {
      // The marker replaces the body inside its disk (its antialiased edge blends the two).
      target = target.mul(1.0 - unit) + unit * marker_level;
    } else if (s.kind == 2) {
      target += unit * (body_.dark_body ? 60.0 : -30.0);
    } else if (s.kind == 4) {
      target += unit * scene_.tank.bubble_level;
    } else {
      target = target.mul(1.0 - unit);
    }
  }
  if (moving) layer += part * weight;
}

cv::Mat FrameRenderer::render(const std::vector<cv::Point2d>& backbone) {
  return render(backbone, static_cast<double>(frames_) * scene_.tank.frame_interval_s);
}

void FrameRenderer::skip(long frames) {
  frames_ += frames;
  if (!noise_.empty()) rng_.discard(3 * static_cast<unsigned long long>(frames));  // as below
}

cv::Mat FrameRenderer::render(const std::vector<cv::Point2d>& backbone, double t) {
  ++frames_;
  cv::Mat img = background_.clone();
  // Motion blur: the body at a few positions over the exposure, from the last frame's on.
  std::vector<std::vector<Shape>> moving;
  const double blur = std::clamp(scene_.tank.motion_blur, 0.0, 1.0);
  if (blur > 0 && last_backbone_.size() == backbone.size() && backbone.size() >= 2) {
    for (int k = 0; k < 5; ++k) {
      const double u = 1.0 - blur * k / 4.0;  // 1: now
      std::vector<cv::Point2d> b(backbone.size());
      for (std::size_t i = 0; i < b.size(); ++i)
        b[i] = last_backbone_[i] + (backbone[i] - last_backbone_[i]) * u;
      moving.push_back(moving_shapes(b));
    }
  } else {
    moving.push_back(moving_shapes(backbone));
  }
  last_backbone_ = backbone;
  std::vector<Shape> over;  // what lies over the body: reflections, bubbles, occluders
  for (const auto& spot : scene_.bright_spots)
    over.push_back({cal_.tank_to_pixels(ring(spot, scene_.bright_spot_radius)), 2});
  if (field_)
    for (const auto& b : field_->bubbles(t))
      over.push_back({cal_.tank_to_pixels(ring(b, scene_.tank.bubble_radius)), 4});
  for (const auto& r : scene_.occluders)
    over.push_back(
        {cal_.tank_to_pixels({r.tl(), {r.x + r.width, r.y}, r.br(), {r.x, r.y + r.height}}), 3});
  // The drawing and the blur happen only in the bounding box of what is drawn.
  const cv::Rect frame(0, 0, img.cols, img.rows);
  cv::Rect roi;
  for (const auto* list : {&over, &moving.front(), &moving.back()})
    for (const auto& s : *list) {
      const cv::Rect b = cv::boundingRect(s.px);
      roi = roi.area() == 0 ? b : (roi | b);
    }
  const int margin = 3 + static_cast<int>(std::ceil(4 * scene_.blur_sigma));
  roi = cv::Rect(roi.x - margin, roi.y - margin, roi.width + 2 * margin, roi.height + 2 * margin) &
        frame;
  if (roi.area() > 0) {
    cv::Mat layer = cv::Mat::zeros(roi.size(), CV_32F);
    for (const auto& shapes : moving)
      draw(layer, shapes, roi.tl(), 1.0 / static_cast<double>(moving.size()), true);
    draw(layer, over, roi.tl(), 1.0, false);
    // The lighting applies to the body too: the layer is an offset from the background.
    cv::Mat unblurred = background_levels_roi(roi) + layer;
    if (scene_.blur_sigma > 0)
      cv::GaussianBlur(unblurred, unblurred, cv::Size(0, 0), scene_.blur_sigma, 0,
                       cv::BORDER_REPLICATE);
    // Keep the pre-blurred background outside the margin where the blur has no body to spread.
    unblurred.copyTo(img(roi));
  }
  if (field_) field_->add_moving_light(img, t);
  if (!noise_.empty()) {  // three draws a frame (skip relies on it)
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
