// Arbitrary datagrams into the cannelloni decoder; whatever decodes must encode back to the same
// bytes (the format has one encoding per datagram).
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "swimbench/drivers/cannelloni.hpp"

using namespace swimbench::drivers;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  CannelloniDatagram d;
  if (decode_cannelloni({data, size}, d) != CannelloniError::kNone) return 0;
  std::vector<std::uint8_t> again;
  encode_cannelloni(d.frames, d.sequence, again);
  if (again.size() != size) abort();
  for (std::size_t i = 0; i < size; ++i) {
    if (again[i] != data[i]) abort();
  }
  return 0;
}
