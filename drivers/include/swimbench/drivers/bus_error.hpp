#pragma once
// SocketCAN error frames (linux/can/error.h) decoded into what the actuator client acts on.
// The bit values are the kernel's; they are repeated here so the decoder needs no Linux header.
#include <cstdint>
#include <string>

#include "swimbench/drivers/can_frame.hpp"

namespace swimbench::drivers {

inline constexpr std::uint32_t kErrTxTimeout = 0x001;
inline constexpr std::uint32_t kErrLostArbitration = 0x002;
inline constexpr std::uint32_t kErrController = 0x004;
inline constexpr std::uint32_t kErrProtocol = 0x008;
inline constexpr std::uint32_t kErrTransceiver = 0x010;
inline constexpr std::uint32_t kErrNoAck = 0x020;
inline constexpr std::uint32_t kErrBusOff = 0x040;
inline constexpr std::uint32_t kErrBusError = 0x080;
inline constexpr std::uint32_t kErrRestarted = 0x100;
inline constexpr std::uint32_t kErrCounters = 0x200;
inline constexpr std::uint32_t kErrAll = 0x1FFFFFFFU;
// data[1] when kErrController is set
inline constexpr std::uint8_t kCtrlRxOverflow = 0x01;
inline constexpr std::uint8_t kCtrlTxOverflow = 0x02;
inline constexpr std::uint8_t kCtrlRxWarning = 0x04;
inline constexpr std::uint8_t kCtrlTxWarning = 0x08;
inline constexpr std::uint8_t kCtrlRxPassive = 0x10;
inline constexpr std::uint8_t kCtrlTxPassive = 0x20;
inline constexpr std::uint8_t kCtrlActive = 0x40;

struct BusErrorEvent {
  bool valid = false;  // an error frame of the right length
  bool bus_off = false;
  bool restarted = false;
  bool error_passive = false;
  bool error_warning = false;
  bool back_to_active = false;
  bool other = false;  // protocol, transceiver, no-ack, arbitration, overflow, tx timeout
  bool has_counters = false;
  std::uint8_t tx_errors = 0;
  std::uint8_t rx_errors = 0;
};

BusErrorEvent decode_error_frame(const CanFrame& frame);
std::string describe(const BusErrorEvent& event);
// An error frame as the kernel would deliver it, for tests and for the UDP transport's peers.
CanFrame make_error_frame(std::uint32_t error_class, std::uint8_t controller_bits = 0,
                          std::uint8_t tx_errors = 0, std::uint8_t rx_errors = 0);

}  // namespace swimbench::drivers
