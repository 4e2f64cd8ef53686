#include <opencv2/imgcodecs.hpp>

#include "swimbench/vision/board_calibration.hpp"

// Reading board views from files is the one part of calibration that needs image codecs; it
// lives in vision_io so that what only tracks or renders never loads them.
namespace swimbench::vision {

IntrinsicsResult calibrate_intrinsics(const std::vector<std::string>& paths,
                                      const BoardSpec& board) {
  std::vector<cv::Mat> images;
  for (const auto& p : paths) images.push_back(cv::imread(p, cv::IMREAD_GRAYSCALE));
  return calibrate_intrinsics(images, paths, board);
}

}  // namespace swimbench::vision
