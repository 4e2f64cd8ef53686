#include "swimbench/vision/calibration_views.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace swimbench::vision {
namespace {

constexpr int kSuper = 2;  // samples per pixel along each axis, averaged (anti-aliasing)
constexpr float kOutside = -1e6f;

cv::Matx33d render_matrix(const CameraCalibration& c) {
  if (c.has_intrinsics) return c.camera_matrix;
  // An ideal camera's file has no camera matrix: the focal length lens_camera uses.
  const double f = 0.95 * c.image_width;
  return {f, 0, c.image_width / 2.0, 0, f, c.image_height / 2.0, 0, 0, 1};
}

// The sample points of a supersampled image, in image pixels.
std::vector<cv::Point2f> sample_points(const CameraCalibration& c) {
  std::vector<cv::Point2f> p;
  p.reserve(static_cast<std::size_t>(c.image_width * c.image_height * kSuper * kSuper));
  for (int y = 0; y < c.image_height * kSuper; ++y)
    for (int x = 0; x < c.image_width * kSuper; ++x)
      p.emplace_back(static_cast<float>((x + 0.5) / kSuper - 0.5),
                     static_cast<float>((y + 0.5) / kSuper - 0.5));
  return p;
}

// Every sample's ray as normalised image coordinates (distortion removed).
std::vector<cv::Point2f> sample_rays(const CameraCalibration& c) {
  std::vector<cv::Point2f> rays;
  cv::undistortPoints(sample_points(c), rays, cv::Mat(render_matrix(c)), c.distortion,
                      cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 40, 1e-10));
  return rays;
}

// Samples `texture` at texture coordinates `map` (per supersample), averages down to the image
// and adds the camera's noise.
cv::Mat finish(const CameraCalibration& c, const cv::Mat& texture, const cv::Mat& map,
               const ViewNoise& noise, unsigned view, double background) {
  cv::Mat fine, out;
  cv::remap(texture, fine, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(background));
  cv::resize(fine, out, cv::Size(c.image_width, c.image_height), 0, 0, cv::INTER_AREA);
  if (noise.sigma > 0) {
    cv::Mat n(out.size(), CV_32F);
    cv::RNG rng(noise.seed * 7919u + view);
    rng.fill(n, cv::RNG::NORMAL, 0.0, noise.sigma);
    cv::Mat f;
    out.convertTo(f, CV_32F);
    f += n;
    f.convertTo(out, CV_8U);  // saturating
  }
  return out;
}

struct BoardPose {
  cv::Vec3d rotation, translation;
};

// Pose k: the board's centre over one of nine places across the image (corners, edges, middle,
// as an operator covers the field of view), tilted by about 25 degrees in a direction that turns
// from view to view, pulled back until every corner of the board is inside the image.
BoardPose board_pose(const CameraCalibration& c, cv::Size2d board_m, int k) {
  const cv::Matx33d K = render_matrix(c);
  const double fx[] = {0.5, 0.28, 0.72, 0.28, 0.72, 0.5, 0.5, 0.28, 0.72};
  const double fy[] = {0.5, 0.3, 0.3, 0.7, 0.7, 0.3, 0.7, 0.5, 0.5};
  const std::vector<cv::Point2f> centre = {{static_cast<float>(fx[k % 9] * c.image_width),
                                            static_cast<float>(fy[k % 9] * c.image_height)}};
  std::vector<cv::Point2f> ray;
  cv::undistortPoints(centre, ray, cv::Mat(K), c.distortion);
  const double th = 2.4 * k, tilt = k == 0 ? 0.0 : 0.45;
  BoardPose p;
  p.rotation = {tilt * std::sin(th), tilt * std::cos(th), 0.2 * std::sin(1.7 * k)};
  double z = K(0, 0) * board_m.width / (0.5 * c.image_width);
  const std::vector<cv::Point3d> corners = {{-board_m.width / 2, -board_m.height / 2, 0},
                                            {board_m.width / 2, -board_m.height / 2, 0},
                                            {board_m.width / 2, board_m.height / 2, 0},
                                            {-board_m.width / 2, board_m.height / 2, 0}};
  for (int tries = 0; tries < 40; ++tries, z *= 1.05) {
    p.translation = {ray[0].x * z, ray[0].y * z, z};
    std::vector<cv::Point2d> px;
    cv::projectPoints(corners, p.rotation, p.translation, cv::Mat(K), c.distortion, px);
    bool inside = true;
    for (const auto& q : px)
      inside = inside && q.x > 6 && q.y > 6 && q.x < c.image_width - 6 && q.y < c.image_height - 6;
    if (inside) break;
  }
  return p;
}

}  // namespace

std::vector<cv::Mat> render_board_views(const CameraCalibration& c, const BoardSpec& board,
                                        int views, const ViewNoise& noise) {
  if (views < 3) throw std::invalid_argument("board views: at least 3");
  const double width_m = board.kind == BoardSpec::Kind::kCharuco ? board.cols * board.square
                                                                 : (board.cols + 3) * board.square;
  // Texture resolution: three texels per supersample where the board is nearest (it then spans
  // half the image's width).
  const double ppm = 3.0 * kSuper * 0.5 * c.image_width / width_m;
  const cv::Mat texture = draw_board(board, ppm);
  const double m_per_texel = width_m / texture.cols;
  const cv::Size2d size_m(width_m, texture.rows * m_per_texel);
  const std::vector<cv::Point2f> rays = sample_rays(c);
  std::vector<cv::Mat> out;
  for (int k = 0; k < views; ++k) {
    const BoardPose p = board_pose(c, size_m, k);
    cv::Matx33d r;
    cv::Rodrigues(p.rotation, r);
    // Board plane (centred metres) -> normalised image: [r1 r2 t]; its inverse maps rays back.
    const cv::Matx33d h(r(0, 0), r(0, 1), p.translation[0], r(1, 0), r(1, 1), p.translation[1],
                        r(2, 0), r(2, 1), p.translation[2]);
    const cv::Matx33d hinv = h.inv();
    cv::Mat map(c.image_height * kSuper, c.image_width * kSuper, CV_32FC2);
    for (int i = 0; i < map.rows * map.cols; ++i) {
      const cv::Vec3d q = hinv * cv::Vec3d(rays[static_cast<std::size_t>(i)].x,
                                           rays[static_cast<std::size_t>(i)].y, 1.0);
      cv::Vec2f& m = map.at<cv::Vec2f>(i / map.cols, i % map.cols);
      m = q[2] > 0
              ? cv::Vec2f(static_cast<float>((q[0] / q[2] + size_m.width / 2) / m_per_texel - 0.5),
                          static_cast<float>((q[1] / q[2] + size_m.height / 2) / m_per_texel - 0.5))
              : cv::Vec2f(kOutside, kOutside);
    }
    out.push_back(finish(c, texture, map, noise, static_cast<unsigned>(k), 150));
  }
  return out;
}

MarkerLayout tank_marker_layout(const CameraCalibration& c, double size) {
  const float w = static_cast<float>(c.image_width), h = static_cast<float>(c.image_height);
  const std::vector<cv::Point2f> px = {{0.15f * w, 0.22f * h}, {0.5f * w, 0.22f * h},
                                       {0.85f * w, 0.22f * h}, {0.15f * w, 0.78f * h},
                                       {0.5f * w, 0.78f * h},  {0.85f * w, 0.78f * h}};
  const std::vector<cv::Point2d> tank = c.pixels_to_tank(px);
  MarkerLayout layout;
  for (std::size_t i = 0; i < tank.size(); ++i)
    layout.markers.push_back(
        {static_cast<int>(i),
         {std::round(tank[i].x * 100) / 100, std::round(tank[i].y * 100) / 100},
         size});
  return layout;
}

cv::Mat render_tank_floor(const CameraCalibration& c, const MarkerLayout& layout,
                          const ViewNoise& noise) {
  const std::vector<cv::Point2d> tank = c.pixels_to_tank(sample_points(c));
  double x0 = tank.front().x, x1 = x0, y0 = tank.front().y, y1 = y0;
  for (const auto& t : tank) {
    x0 = std::min(x0, t.x), x1 = std::max(x1, t.x);
    y0 = std::min(y0, t.y), y1 = std::max(y1, t.y);
  }
  const cv::Rect2d area(x0 - 0.05, y0 - 0.05, x1 - x0 + 0.1, y1 - y0 + 0.1);
  const double ppm = 3.0 * kSuper / c.metres_per_pixel();
  const cv::Mat floor = draw_markers(layout, area, ppm);
  cv::Mat map(c.image_height * kSuper, c.image_width * kSuper, CV_32FC2);
  for (int i = 0; i < map.rows * map.cols; ++i) {
    const cv::Point2d& t = tank[static_cast<std::size_t>(i)];
    map.at<cv::Vec2f>(i / map.cols, i % map.cols) =
        cv::Vec2f(static_cast<float>((t.x - area.x) * ppm - 0.5),
                  static_cast<float>((area.y + area.height - t.y) * ppm - 0.5));
  }
  return finish(c, floor, map, noise, 1000u, 255);
}

}  // namespace swimbench::vision
