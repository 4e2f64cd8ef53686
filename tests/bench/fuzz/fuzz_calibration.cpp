// Arbitrary bytes as a camera calibration (OpenCV FileStorage: YAML, JSON or XML, which it tells
// by the content): a calibration that maps pixels to finite tank points, or a CalibrationError
// naming the file. Anything else stops the fuzzer.
#include <cmath>
#include <cstdlib>

#include "fuzz_input_file.hpp"
#include "swimbench/vision/camera_calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = swimbench::fuzz::write_input(data, size, "fuzz-calibration.yaml");
  try {
    const auto c = swimbench::vision::read_calibration(path);
    const auto p = c.pixels_to_tank({cv::Point2f(0.5f * static_cast<float>(c.image_width),
                                                 0.5f * static_cast<float>(c.image_height))});
    if (p.size() != 1 || !std::isfinite(p[0].x) || !std::isfinite(p[0].y)) std::abort();
    if (!std::isfinite(c.metres_per_pixel())) std::abort();
  } catch (const swimbench::vision::CalibrationError& e) {
    if (!swimbench::fuzz::names_the_file(e, path)) std::abort();
  }
  return 0;
}
