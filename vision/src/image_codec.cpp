#include "swimbench/vision/image_codec.hpp"

#include <opencv2/imgcodecs.hpp>

namespace swimbench::vision {

std::vector<unsigned char> encode_jpeg(const cv::Mat& image, int quality) {
  std::vector<unsigned char> out;
  cv::imencode(".jpg", image, out, {cv::IMWRITE_JPEG_QUALITY, quality});
  return out;
}

namespace {

// Width and height from the first start-of-frame segment, read before the codec allocates
// anything: a forged header must not make it allocate what it claims. False without one.
bool frame_size(const unsigned char* d, std::size_t size, int& w, int& h) {
  std::size_t i = 2;
  while (i + 9 <= size) {
    if (d[i] != 0xFF) return false;
    const unsigned char marker = d[i + 1];
    const std::size_t length = (std::size_t{d[i + 2]} << 8) | d[i + 3];
    const bool sof =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      h = (d[i + 5] << 8) | d[i + 6];
      w = (d[i + 7] << 8) | d[i + 8];
      return true;
    }
    if (length < 2) return false;
    i += 2 + length;
  }
  return false;
}

}  // namespace

cv::Mat decode_jpeg(const unsigned char* data, std::size_t size) {
  // SOI marker first: anything else is refused before the codec sees it (imdecode would also
  // try every other format it knows on the bytes).
  if (size < 4 || size > (std::size_t{1} << 30) || data[0] != 0xFF || data[1] != 0xD8) return {};
  // The end-of-image marker (a camera may pad after it): libjpeg decodes a cut-off file with a
  // warning only, grey where the rest was, which the tracker must not take for the body.
  bool ends = false;
  for (std::size_t i = size - 2, n = 0; n < 256 && !ends; --i, ++n) {
    ends = data[i] == 0xFF && data[i + 1] == 0xD9;
    if (i == 0) break;
  }
  if (!ends) return {};
  int w = 0, h = 0;
  if (!frame_size(data, size, w, h) || w <= 0 || h <= 0 || w > 16384 || h > 16384) return {};
  try {
    const cv::Mat bytes(1, static_cast<int>(size), CV_8UC1, const_cast<unsigned char*>(data));
    cv::Mat img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    if (img.empty() || img.depth() != CV_8U || (img.channels() != 1 && img.channels() != 3) ||
        img.cols > 16384 || img.rows > 16384)
      return {};
    return img;
  } catch (const cv::Exception&) {
    return {};
  }
}

}  // namespace swimbench::vision
