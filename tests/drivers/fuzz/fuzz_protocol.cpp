// Arbitrary frames into every protocol decoder and both state machines: no crash, no sanitizer
// report, and the node never holds a setpoint beyond its limit whatever arrives.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "swimbench/drivers/actuator_client.hpp"
#include "swimbench/drivers/node_controller.hpp"

using namespace swimbench::drivers;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  NodeControllerConfig nc;
  nc.protocol = {1, 127, 7, false};
  NodeController classic(nc);
  nc.protocol.fd = true;
  NodeController fd(nc);
  ActuatorClientConfig cc;
  cc.protocol = {1, 127, 7, false};
  cc.envelope = ActuatorEnvelope(7);
  ActuatorClient client(cc);
  classic.boot(0);
  fd.boot(0);
  client.enable(0);
  std::uint64_t now = 1000;
  // Records of 6 + len bytes: id (4), len byte (bit 7: FD), time step, data.
  while (size >= 6) {
    CanFrame f;
    std::memcpy(&f.id, data, 4);
    f.fd = (data[4] & 0x80) != 0;
    f.len = static_cast<std::uint8_t>(data[4] & 0x7F);
    if (f.len > kCanFdMaxLen) f.len = kCanFdMaxLen;
    now += data[5] * 100U;
    data += 6;
    size -= 6;
    const std::size_t n = f.len < size ? f.len : size;
    std::memcpy(f.data.data(), data, n);
    data += n;
    size -= n;
    classic.on_frame(f, now);
    fd.on_frame(f, now);
    client.on_frame(f, now);
    classic.tick(now);
    fd.tick(now);
    (void)decode_error_frame(f);
    for (unsigned c = 0; c < 7; ++c) {
      if (classic.setpoint_raw(c) > nc.max_raw || classic.setpoint_raw(c) < -nc.max_raw) abort();
      if (fd.setpoint_raw(c) > nc.max_raw || fd.setpoint_raw(c) < -nc.max_raw) abort();
    }
    CanFrame out;
    while (classic.pop_outbox(out)) {
    }
    while (fd.pop_outbox(out)) {
    }
  }
  return 0;
}
