// The calibration file (formats.md): OpenCV FileStorage's YAML or JSON, written by OpenCV and
// read here with yaml-cpp. OpenCV 4.6's own parser hangs on some malformed files (a NUL byte;
// found by fuzzing, tests/bench/fuzz) and allocates the rows x cols a matrix claims before its
// data; this reader bounds both and names the field of every refusal.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>

#include "swimbench/vision/camera_calibration.hpp"

namespace swimbench::vision {

namespace {

constexpr int kMaxMatrixSide = 16;  // a calibration's matrices are 3x3 and 1x14 at most

// OpenCV's YAML begins with "%YAML:1.0", a directive only OpenCV reads (YAML's is "%YAML 1.x"):
// that line is dropped. JSON is read as the YAML it is.
YAML::Node load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path))
    throw CalibrationError(path, "file", "a readable file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.size() > (std::size_t{1} << 20))
    throw CalibrationError(path, "file", "a text file under 1 MB");
  if (text.find('\0') != std::string::npos)
    throw CalibrationError(path, "file", "text (it holds a NUL byte)");
  if (text.rfind("%YAML:", 0) == 0) text.erase(0, text.find('\n'));
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw CalibrationError(path, "file",
                           std::string("OpenCV FileStorage YAML or JSON (") + e.what() + ")");
  }
  if (!root.IsMap()) throw CalibrationError(path, "(top)", "a mapping of named fields");
  return root;
}

bool integer_in(const YAML::Node& n, long lo, long hi, long& v) {
  if (!n || !n.IsScalar()) return false;
  try {
    v = n.as<long>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return v >= lo && v <= hi;
}

int read_size(const YAML::Node& root, const std::string& path, const char* field) {
  long v = 0;
  if (!integer_in(root[field], 1, 1 << 16, v))
    throw CalibrationError(path, field, "a positive integer (at most 65536)");
  return static_cast<int>(v);
}

// An opencv-matrix: rows, cols, dt and rows x cols finite numbers in `data`; `rows` or `cols`
// of 0 takes any size.
cv::Mat read_matrix(const YAML::Node& root, const std::string& path, const char* field, int rows,
                    int cols) {
  const YAML::Node n = root[field];
  long r = 0, c = 0;
  if (!n || !n.IsMap() || !integer_in(n["rows"], 1, kMaxMatrixSide, r) ||
      !integer_in(n["cols"], 1, kMaxMatrixSide, c) || !n["data"] || !n["data"].IsSequence() ||
      n["data"].size() != static_cast<std::size_t>(r * c))
    throw CalibrationError(path, field, "a matrix (rows and cols 1..16, rows x cols numbers)");
  if ((rows > 0 && r != rows) || (cols > 0 && c != cols)) {
    throw CalibrationError(path, field,
                           "a " + std::to_string(rows > 0 ? rows : 1) + "x" +
                               (cols > 0 ? std::to_string(cols) : std::string("K")) + " matrix");
  }
  cv::Mat m(static_cast<int>(r), static_cast<int>(c), CV_64F);
  for (long i = 0; i < r * c; ++i) {
    double v = 0;
    try {
      v = n["data"][static_cast<std::size_t>(i)].as<double>();
    } catch (const YAML::Exception&) {
      throw CalibrationError(path, field, "numbers");
    }
    if (!std::isfinite(v)) throw CalibrationError(path, field, "finite numbers");
    m.at<double>(static_cast<int>(i / c), static_cast<int>(i % c)) = v;
  }
  return m;
}

void read_intrinsics(const YAML::Node& root, const std::string& path, CameraCalibration& c) {
  const cv::Mat k = read_matrix(root, path, "camera_matrix", 3, 3);
  c.camera_matrix = cv::Matx33d(k.ptr<double>());
  if (c.camera_matrix(0, 0) <= 0 || c.camera_matrix(1, 1) <= 0) {
    throw CalibrationError(path, "camera_matrix", "positive focal lengths");
  }
  if (c.camera_matrix(2, 0) != 0 || c.camera_matrix(2, 1) != 0 || c.camera_matrix(2, 2) != 1)
    throw CalibrationError(path, "camera_matrix", "a last row of 0 0 1");
  cv::Mat d = read_matrix(root, path, "distortion_coefficients", 0, 0);
  if (d.rows != 1 && d.cols != 1)
    throw CalibrationError(path, "distortion_coefficients", "a 1xK matrix");
  d = d.reshape(1, 1);
  if (d.cols != 4 && d.cols != 5 && d.cols != 8 && d.cols != 12 && d.cols != 14) {
    throw CalibrationError(path, "distortion_coefficients", "4, 5, 8, 12 or 14 coefficients");
  }
  c.distortion.assign(d.ptr<double>(), d.ptr<double>() + d.cols);
  c.has_intrinsics = true;
}

// Every part of the image lands in the tank plane, at a scale a camera can have: the
// homography's horizon (its third row's zero) does not cross the image, so its third coordinate
// has one sign at the four corners, and the tracker's pixel sizes of the body stay finite.
void require_whole_image_mapped(const CameraCalibration& c, const std::string& path) {
  const float w = static_cast<float>(c.image_width), v = static_cast<float>(c.image_height);
  const cv::Matx33d& m = c.tank_homography;
  int positive = 0;
  for (const cv::Point2f& p : {cv::Point2f(0, 0), {w, 0}, {0, v}, {w, v}})
    positive += m(2, 0) * p.x + m(2, 1) * p.y + m(2, 2) > 0;
  const char* expected = "a map of the whole image to finite points of the tank plane";
  if (positive != 0 && positive != 4) throw CalibrationError(path, "tank_homography", expected);
  for (const cv::Point2d& t : c.pixels_to_tank({{0, 0}, {w, 0}, {0, v}, {w, v}, {w / 2, v / 2}}))
    if (!std::isfinite(t.x) || !std::isfinite(t.y))
      throw CalibrationError(path, c.has_intrinsics ? "camera_matrix" : "tank_homography",
                             expected);
  const double scale = c.metres_per_pixel();
  if (!(scale >= 1e-8 && scale <= 100))
    throw CalibrationError(path, "tank_homography", "a scale of 1e-8 to 100 metres per pixel");
}

}  // namespace

CameraCalibration read_calibration(const std::string& path) {
  const YAML::Node root = load(path);
  CameraCalibration c;
  c.image_width = read_size(root, path, "image_width");
  c.image_height = read_size(root, path, "image_height");
  const cv::Mat h = read_matrix(root, path, "tank_homography", 3, 3);
  c.tank_homography = cv::Matx33d(h.ptr<double>());
  if (std::abs(cv::determinant(h)) < 1e-15) {
    throw CalibrationError(path, "tank_homography", "an invertible matrix");
  }
  const bool has_k = static_cast<bool>(root["camera_matrix"]);
  const bool has_d = static_cast<bool>(root["distortion_coefficients"]);
  if (has_k != has_d) {
    throw CalibrationError(path, has_k ? "distortion_coefficients" : "camera_matrix",
                           "both camera_matrix and distortion_coefficients, or neither");
  }
  if (has_k) read_intrinsics(root, path, c);
  require_whole_image_mapped(c, path);
  return c;
}

void write_calibration(const std::string& path, const CameraCalibration& c) {
  const std::filesystem::path target(path);
  const std::filesystem::path tmp = target.parent_path() / (".tmp-" + target.filename().string());
  {
    cv::FileStorage fs(tmp.string(), cv::FileStorage::WRITE | (target.extension() == ".json"
                                                                   ? cv::FileStorage::FORMAT_JSON
                                                                   : cv::FileStorage::FORMAT_YAML));
    if (!fs.isOpened()) throw std::runtime_error("cannot write " + path);
    fs << "image_width" << c.image_width << "image_height" << c.image_height;
    if (c.has_intrinsics) {
      fs << "camera_matrix" << cv::Mat(c.camera_matrix);
      fs << "distortion_coefficients" << cv::Mat(c.distortion, true).reshape(1, 1);
    }
    fs << "tank_homography" << cv::Mat(c.tank_homography);
  }
  std::filesystem::rename(tmp, target);
}

}  // namespace swimbench::vision
