#include "swimbench/drivers/cannelloni.hpp"

namespace swimbench::drivers {

std::size_t cannelloni_frame_size(const CanFrame& frame) {
  const std::size_t data = frame.remote() ? 0 : frame.len;
  return 4 + 1 + (frame.fd ? 1 : 0) + data;
}

void encode_cannelloni(std::span<const CanFrame> frames, std::uint8_t sequence,
                       std::vector<std::uint8_t>& out) {
  out.clear();
  out.push_back(kCannelloniVersion);
  out.push_back(kCannelloniOpData);
  out.push_back(sequence);
  const auto count = static_cast<std::uint16_t>(frames.size());
  out.push_back(static_cast<std::uint8_t>(count >> 8));
  out.push_back(static_cast<std::uint8_t>(count & 0xFF));
  for (const CanFrame& f : frames) {
    for (int shift = 24; shift >= 0; shift -= 8) {
      out.push_back(static_cast<std::uint8_t>((f.id >> shift) & 0xFF));
    }
    out.push_back(static_cast<std::uint8_t>(f.len | (f.fd ? kCannelloniFdBit : 0)));
    if (f.fd) out.push_back(f.flags);
    if (!f.remote()) out.insert(out.end(), f.data.begin(), f.data.begin() + f.len);
  }
}

const char* describe(CannelloniError error) {
  switch (error) {
    case CannelloniError::kNone:
      return "ok";
    case CannelloniError::kTooShort:
      return "datagram shorter than the 5-byte header";
    case CannelloniError::kVersion:
      return "not cannelloni version 2";
    case CannelloniError::kOpCode:
      return "op code is not DATA";
    case CannelloniError::kTruncated:
      return "frame count promises more bytes than sent";
    case CannelloniError::kBadLength:
      return "frame length invalid for its kind";
    case CannelloniError::kTrailing:
      return "bytes after the last frame";
  }
  return "unknown";
}

CannelloniError decode_cannelloni(std::span<const std::uint8_t> bytes,
                                  CannelloniDatagram& datagram) {
  datagram.frames.clear();
  if (bytes.size() < kCannelloniHeaderSize) return CannelloniError::kTooShort;
  if (bytes[0] != kCannelloniVersion) return CannelloniError::kVersion;
  if (bytes[1] != kCannelloniOpData) return CannelloniError::kOpCode;
  datagram.sequence = bytes[2];
  const unsigned count = (static_cast<unsigned>(bytes[3]) << 8) | bytes[4];
  std::size_t at = kCannelloniHeaderSize;
  for (unsigned i = 0; i < count; ++i) {
    if (bytes.size() - at < 5) return CannelloniError::kTruncated;
    CanFrame f;
    f.id = (static_cast<std::uint32_t>(bytes[at]) << 24) |
           (static_cast<std::uint32_t>(bytes[at + 1]) << 16) |
           (static_cast<std::uint32_t>(bytes[at + 2]) << 8) | bytes[at + 3];
    const std::uint8_t len_byte = bytes[at + 4];
    at += 5;
    f.fd = (len_byte & kCannelloniFdBit) != 0;
    f.len = static_cast<std::uint8_t>(len_byte & ~kCannelloniFdBit);
    if (f.fd) {
      if (at >= bytes.size()) return CannelloniError::kTruncated;
      f.flags = bytes[at++];
      if (!valid_fd_length(f.len) || f.remote()) return CannelloniError::kBadLength;
    } else if (f.len > kCanMaxLen) {
      return CannelloniError::kBadLength;
    }
    const std::size_t data = f.remote() ? 0 : f.len;
    if (bytes.size() - at < data) return CannelloniError::kTruncated;
    for (std::size_t k = 0; k < data; ++k) f.data[k] = bytes[at + k];
    at += data;
    datagram.frames.push_back(f);
  }
  if (at != bytes.size()) return CannelloniError::kTrailing;
  return CannelloniError::kNone;
}

}  // namespace swimbench::drivers
