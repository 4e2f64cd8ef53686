#include "swimbench/vision/board_calibration.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "aruco_compat.hpp"

namespace swimbench::vision {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, sep)) out.push_back(part);
  return out;
}

cv::Mat to_gray(const cv::Mat& img) {
  if (img.channels() == 1) return img;
  cv::Mat g;
  cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
  return g;
}

cv::Point2d point(const nlohmann::json& j, const std::string& path, const std::string& field) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw std::runtime_error(path + ": " + field + ": expected [number, number]");
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
}

}  // namespace

BoardSpec parse_board_spec(const std::string& spec) {
  const auto parts = split(spec, ':');
  BoardSpec b;
  auto size = [&](const std::string& s) {
    const auto x = s.find('x');
    if (x == std::string::npos)
      throw std::invalid_argument("board size '" + s + "' is not COLSxROWS");
    b.cols = std::stoi(s.substr(0, x));
    b.rows = std::stoi(s.substr(x + 1));
    if (b.cols < 3 || b.rows < 3) throw std::invalid_argument("board needs at least 3x3");
  };
  try {
    if (parts.size() == 3 && parts[0] == "chessboard") {
      b.kind = BoardSpec::Kind::kChessboard;
      size(parts[1]);
      b.square = std::stod(parts[2]);
    } else if ((parts.size() == 4 || parts.size() == 5) && parts[0] == "charuco") {
      b.kind = BoardSpec::Kind::kCharuco;
      size(parts[1]);
      b.square = std::stod(parts[2]);
      b.marker = std::stod(parts[3]);
      if (parts.size() == 5) b.dictionary = parts[4];
      if (!(b.marker > 0 && b.marker < b.square))
        throw std::invalid_argument("marker must be smaller than the square");
    } else {
      throw std::invalid_argument("");
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("board '" + spec +
                                "': " + (e.what()[0] ? std::string(e.what()) + "; " : "") +
                                "expected chessboard:COLSxROWS:SQUARE (inner corners, metres) or "
                                "charuco:COLSxROWS:SQUARE:MARKER[:DICT] (squares, metres)");
  }
  if (!(b.square > 0)) throw std::invalid_argument("board '" + spec + "': square must be positive");
  return b;
}

IntrinsicsResult calibrate_intrinsics(const std::vector<cv::Mat>& images,
                                      const std::vector<std::string>& names,
                                      const BoardSpec& board) {
  IntrinsicsResult r;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  cv::Size size;
  const auto charuco_positions =
      aruco::charuco_corner_positions(board.cols, board.rows, board.square);
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (images[i].empty()) {
      r.rejected.push_back(names[i] + ": cannot read the image");
      continue;
    }
    const cv::Mat g = to_gray(images[i]);
    if (size.area() == 0) size = g.size();
    if (g.size() != size) {
      r.rejected.push_back(names[i] + ": size differs from the first image");
      continue;
    }
    if (board.kind == BoardSpec::Kind::kChessboard) {
      std::vector<cv::Point2f> corners;
      const cv::Size pattern(board.cols, board.rows);
      if (!cv::findChessboardCorners(g, pattern, corners,
                                     cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
        r.rejected.push_back(names[i] + ": chessboard not found");
        continue;
      }
      cv::cornerSubPix(g, corners, cv::Size(5, 5), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 1e-3));
      std::vector<cv::Point3f> obj;
      for (int y = 0; y < board.rows; ++y) {
        for (int x = 0; x < board.cols; ++x) {
          obj.emplace_back(static_cast<float>(x * board.square),
                           static_cast<float>(y * board.square), 0.f);
        }
      }
      object.push_back(obj);
      image.push_back(corners);
    } else {
      const aruco::CharucoView v = aruco::detect_charuco(g, board.cols, board.rows, board.square,
                                                         board.marker, board.dictionary);
      if (v.ids.size() < 6) {
        r.rejected.push_back(names[i] + ": " + std::to_string(v.ids.size()) +
                             " ChArUco corners (need 6)");
        continue;
      }
      std::vector<cv::Point3f> obj;
      for (int id : v.ids) obj.push_back(charuco_positions[static_cast<std::size_t>(id)]);
      object.push_back(obj);
      image.push_back(v.corners);
    }
  }
  r.views_used = static_cast<int>(object.size());
  if (r.views_used < 3) {
    throw std::runtime_error("the board was found in " + std::to_string(r.views_used) +
                             " image(s); calibration needs at least 3 views at different angles");
  }
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  r.rms_px = cv::calibrateCamera(object, image, size, k, d, rvecs, tvecs);
  r.calibration.image_width = size.width;
  r.calibration.image_height = size.height;
  r.calibration.has_intrinsics = true;
  r.calibration.camera_matrix = cv::Matx33d(k.ptr<double>());
  r.calibration.distortion.assign(d.ptr<double>(), d.ptr<double>() + d.total());
  return r;
}

MarkerLayout read_marker_layout(const std::string& path) {
  const nlohmann::json j = read_json(path);
  MarkerLayout l;
  if (j.contains("dictionary")) {
    if (!j["dictionary"].is_string())
      throw std::runtime_error(path + ": dictionary: expected a name");
    l.dictionary = j["dictionary"];
  }
  if (!j.contains("markers") || !j["markers"].is_array() || j["markers"].empty()) {
    throw std::runtime_error(path + ": markers: expected a non-empty array");
  }
  for (std::size_t i = 0; i < j["markers"].size(); ++i) {
    const auto& m = j["markers"][i];
    const std::string at = "markers[" + std::to_string(i) + "]";
    if (!m.is_object() || !m.contains("id") || !m["id"].is_number_integer()) {
      throw std::runtime_error(path + ": " + at + ".id: expected an integer");
    }
    TankMarker t;
    t.id = m["id"];
    if (!m.contains("centre"))
      throw std::runtime_error(path + ": " + at + ".centre: expected [x, y]");
    t.centre = point(m["centre"], path, at + ".centre");
    if (!m.contains("size") || !m["size"].is_number() || !(m["size"].get<double>() > 0)) {
      throw std::runtime_error(path + ": " + at + ".size: expected a positive number (metres)");
    }
    t.size = m["size"];
    l.markers.push_back(t);
  }
  return l;
}

std::vector<PointPair> read_point_pairs(const std::string& path) {
  const nlohmann::json j = read_json(path);
  if (!j.contains("points") || !j["points"].is_array())
    throw std::runtime_error(path + ": points: expected an array");
  std::vector<PointPair> out;
  for (std::size_t i = 0; i < j["points"].size(); ++i) {
    const auto& p = j["points"][i];
    const std::string at = "points[" + std::to_string(i) + "]";
    if (!p.is_object() || !p.contains("pixel") || !p.contains("tank")) {
      throw std::runtime_error(path + ": " + at +
                               ": expected {\"pixel\": [u, v], \"tank\": [x, y]}");
    }
    out.push_back({point(p["pixel"], path, at + ".pixel"), point(p["tank"], path, at + ".tank")});
  }
  if (out.size() < 4) throw std::runtime_error(path + ": points: expected at least 4 pairs");
  return out;
}

namespace {

TankResult fit_homography(const CameraCalibration& intrinsics,
                          const std::vector<cv::Point2f>& pixels,
                          const std::vector<cv::Point2f>& tank) {
  if (pixels.size() < 4)
    throw std::runtime_error("the tank homography needs at least 4 points, got " +
                             std::to_string(pixels.size()));
  TankResult r;
  r.calibration = intrinsics;
  std::vector<cv::Point2f> undistorted = pixels;
  if (intrinsics.has_intrinsics && !intrinsics.distortion.empty()) {
    cv::undistortPoints(pixels, undistorted, cv::Mat(intrinsics.camera_matrix),
                        intrinsics.distortion, cv::noArray(), cv::Mat(intrinsics.camera_matrix));
  }
  const cv::Mat h = cv::findHomography(undistorted, tank, 0);
  if (h.empty()) throw std::runtime_error("the points do not determine a homography (collinear?)");
  r.calibration.tank_homography = cv::Matx33d(h.ptr<double>());
  const auto mapped = r.calibration.pixels_to_tank(pixels);
  double se = 0;
  for (std::size_t i = 0; i < mapped.size(); ++i) {
    se += std::pow(mapped[i].x - tank[i].x, 2) + std::pow(mapped[i].y - tank[i].y, 2);
  }
  r.rms_m = std::sqrt(se / static_cast<double>(mapped.size()));
  r.points = static_cast<int>(pixels.size());
  return r;
}

}  // namespace

TankResult calibrate_tank(const cv::Mat& image, const CameraCalibration& intrinsics,
                          const MarkerLayout& layout) {
  const aruco::Detection d = aruco::detect_markers(to_gray(image), layout.dictionary);
  std::vector<cv::Point2f> px, tank;
  std::vector<int> seen;
  for (std::size_t i = 0; i < d.ids.size(); ++i) {
    for (const TankMarker& m : layout.markers) {
      if (m.id != d.ids[i]) continue;
      const double h = m.size / 2;
      // ArUco corner order: the marker's top-left, top-right, bottom-right, bottom-left.
      const cv::Point2d c[4] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
      for (int k = 0; k < 4; ++k) {
        px.push_back(d.corners[i][static_cast<std::size_t>(k)]);
        tank.emplace_back(static_cast<float>(m.centre.x + c[k].x),
                          static_cast<float>(m.centre.y + c[k].y));
      }
      seen.push_back(m.id);
    }
  }
  if (seen.empty()) {
    throw std::runtime_error("none of the layout's " + std::to_string(layout.markers.size()) +
                             " markers was found in the image (" + std::to_string(d.ids.size()) +
                             " markers of " + layout.dictionary + " seen)");
  }
  TankResult r = fit_homography(intrinsics, px, tank);
  r.markers_seen = seen;
  return r;
}

TankResult calibrate_tank(const CameraCalibration& intrinsics,
                          const std::vector<PointPair>& pairs) {
  std::vector<cv::Point2f> px, tank;
  for (const auto& p : pairs) {
    px.emplace_back(static_cast<float>(p.pixel.x), static_cast<float>(p.pixel.y));
    tank.emplace_back(static_cast<float>(p.tank.x), static_cast<float>(p.tank.y));
  }
  return fit_homography(intrinsics, px, tank);
}

cv::Mat draw_board(const BoardSpec& b, double ppm) {
  if (b.kind == BoardSpec::Kind::kCharuco) {
    const int w = static_cast<int>(std::lround(b.cols * b.square * ppm)),
              h = static_cast<int>(std::lround(b.rows * b.square * ppm));
    return aruco::draw_charuco(b.cols, b.rows, b.square, b.marker, b.dictionary, cv::Size(w, h));
  }
  // Inner corners cols x rows: (cols + 1) x (rows + 1) squares, with a white margin of one square.
  const int sq = static_cast<int>(std::lround(b.square * ppm));
  cv::Mat img(sq * (b.rows + 3), sq * (b.cols + 3), CV_8U, cv::Scalar(255));
  for (int y = 0; y <= b.rows; ++y) {
    for (int x = 0; x <= b.cols; ++x) {
      if ((x + y) % 2 == 0)
        cv::rectangle(img, cv::Rect((x + 1) * sq, (y + 1) * sq, sq, sq), cv::Scalar(0), cv::FILLED);
    }
  }
  return img;
}

cv::Mat draw_markers(const MarkerLayout& layout, cv::Rect2d area, double ppm) {
  const int w = static_cast<int>(std::lround(area.width * ppm)),
            h = static_cast<int>(std::lround(area.height * ppm));
  cv::Mat img(h, w, CV_8U, cv::Scalar(255));
  for (const TankMarker& m : layout.markers) {
    const int side = static_cast<int>(std::lround(m.size * ppm));
    const cv::Mat mk = aruco::draw_marker(layout.dictionary, m.id, side);
    // Tank y up, image rows down.
    const int x0 = static_cast<int>(std::lround((m.centre.x - m.size / 2 - area.x) * ppm));
    const int y0 =
        static_cast<int>(std::lround((area.y + area.height - (m.centre.y + m.size / 2)) * ppm));
    const cv::Rect r(x0, y0, side, side);
    if ((r & cv::Rect(0, 0, w, h)) != r)
      throw std::runtime_error("marker " + std::to_string(m.id) + " outside the drawn area");
    mk.copyTo(img(r));
  }
  return img;
}

}  // namespace swimbench::vision
