#include "swimbench/drivers/bus_error.hpp"

namespace swimbench::drivers {

BusErrorEvent decode_error_frame(const CanFrame& f) {
  BusErrorEvent e;
  if (!f.error() || f.fd || f.len != kCanMaxLen) return e;
  e.valid = true;
  const std::uint32_t cls = f.id & kCanEffMask;
  e.bus_off = (cls & kErrBusOff) != 0;
  e.restarted = (cls & kErrRestarted) != 0;
  if ((cls & kErrController) != 0) {
    const std::uint8_t c = f.data[1];
    e.error_passive = (c & (kCtrlRxPassive | kCtrlTxPassive)) != 0;
    e.error_warning = (c & (kCtrlRxWarning | kCtrlTxWarning)) != 0;
    e.back_to_active = (c & kCtrlActive) != 0;
    e.other = (c & (kCtrlRxOverflow | kCtrlTxOverflow)) != 0;
  }
  e.other = e.other || (cls & (kErrTxTimeout | kErrLostArbitration | kErrProtocol |
                               kErrTransceiver | kErrNoAck | kErrBusError)) != 0;
  e.has_counters = (cls & kErrCounters) != 0;
  if (e.has_counters) {
    e.tx_errors = f.data[6];
    e.rx_errors = f.data[7];
  }
  return e;
}

std::string describe(const BusErrorEvent& e) {
  if (!e.valid) return "malformed error frame";
  std::string s;
  auto add = [&s](const char* what) {
    if (!s.empty()) s += ", ";
    s += what;
  };
  if (e.bus_off) add("bus-off");
  if (e.restarted) add("restarted");
  if (e.error_passive) add("error-passive");
  if (e.error_warning) add("error-warning");
  if (e.back_to_active) add("error-active again");
  if (e.other) add("bus error");
  if (e.has_counters) {
    add(("tx errors " + std::to_string(e.tx_errors) + " rx errors " + std::to_string(e.rx_errors))
            .c_str());
  }
  return s.empty() ? "error frame" : s;
}

CanFrame make_error_frame(std::uint32_t error_class, std::uint8_t controller_bits,
                          std::uint8_t tx_errors, std::uint8_t rx_errors) {
  CanFrame f;
  f.id = kCanErrFlag | (error_class & kCanEffMask);
  f.len = kCanMaxLen;
  f.data[1] = controller_bits;
  f.data[6] = tx_errors;
  f.data[7] = rx_errors;
  return f;
}

}  // namespace swimbench::drivers
