#pragma once
// JPEG for camera frames on the wire, so that a session log of the camera stays small (a 640x480
// grey frame: 300 kB raw, about 20 kB at quality 80).
#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

namespace swimbench::vision {

// `image` (8-bit grey or BGR) as JPEG at `quality` (1 to 100).
std::vector<unsigned char> encode_jpeg(const cv::Mat& image, int quality);
// The image in `data`, with the channels it was encoded with; empty if it is no JPEG, one cut
// off before its end marker, or one of more than 16384 pixels a side.
cv::Mat decode_jpeg(const unsigned char* data, std::size_t size);

}  // namespace swimbench::vision
