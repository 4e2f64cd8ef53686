// Arbitrary text into the candump -l and cansend parsers; what parses must print and parse back
// to the same frame.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "swimbench/drivers/frame_text.hpp"

using namespace swimbench::drivers;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  CandumpRecord r;
  if (parse_candump_line(text, r, error)) {
    CandumpRecord back;
    if (!parse_candump_line(format_candump_line(r), back, error)) abort();
    if (!(back.frame == r.frame) || back.interface != r.interface || back.seconds != r.seconds) {
      abort();
    }
  }
  CanFrame f;
  if (parse_frame_text(text, f, error)) {
    CanFrame back;
    if (!parse_frame_text(format_frame_text(f), back, error) || !(back == f)) abort();
  }
  return 0;
}
