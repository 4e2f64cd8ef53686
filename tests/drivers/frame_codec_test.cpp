// Frame text (cansend / candump -l), cannelloni datagrams byte for byte, the kernel struct
// mapping, and the protocol codec with its integrity checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "swimbench/drivers/actuator_protocol.hpp"
#include "swimbench/drivers/bus_error.hpp"
#include "swimbench/drivers/cannelloni.hpp"
#include "swimbench/drivers/frame_text.hpp"
#include "swimbench/drivers/linux_can.hpp"

namespace swimbench::drivers {
namespace {

CanFrame parse(const std::string& text) {
  CanFrame f;
  std::string error;
  EXPECT_TRUE(parse_frame_text(text, f, error)) << text << ": " << error;
  return f;
}

TEST(FrameText, CansendSyntax) {
  CanFrame f = parse("123#DEADBEEF");
  EXPECT_EQ(f.id, 0x123U);
  EXPECT_EQ(f.len, 4);
  EXPECT_EQ(f.data[0], 0xDE);
  EXPECT_EQ(f.data[3], 0xEF);
  f = parse("12345678#00.11.22");
  EXPECT_EQ(f.id, 0x12345678U | kCanEffFlag);
  EXPECT_EQ(f.len, 3);
  EXPECT_EQ(f.data[2], 0x22);
  f = parse("5A1#R");
  EXPECT_TRUE(f.remote());
  EXPECT_EQ(f.len, 0);
  f = parse("5A1#R3");
  EXPECT_EQ(f.len, 3);
  f = parse("123##1DEAD");
  EXPECT_TRUE(f.fd);
  EXPECT_EQ(f.flags, kCanFdBrs);
  EXPECT_EQ(f.len, 2);
  f = parse("20000004#0004000000000000");
  EXPECT_TRUE(f.error());
  EXPECT_FALSE(f.extended());
  f = parse("123#");
  EXPECT_EQ(f.len, 0);
}

TEST(FrameText, FormatsAsCanUtilsPrints) {
  for (const char* text : {"123#DEADBEEF", "12345678#001122", "5A1#R", "5A1#R3", "123##1DEAD",
                           "123##0", "20000004#0004000000000000", "7FF#0102030405060708"}) {
    EXPECT_EQ(format_frame_text(parse(text)), text);
  }
  EXPECT_EQ(format_frame_text(parse("1bc#de")), "1BC#DE");
}

TEST(FrameText, RejectsMalformedFramesWithAReason) {
  for (const char* text :
       {"", "123", "12#00", "1234#00", "800#00", "12G#00", "123#0", "123#GG",
        "123#000102030405060708", "123##", "123##G00", "123##800", "123##1000102030405060708090A",
        "123#R9", "123#RX", "60000000#00", "20000004##100", "ACC1C3CC#", "80000001#00"}) {
    CanFrame f;
    std::string error;
    EXPECT_FALSE(parse_frame_text(text, f, error)) << "accepted '" << text << "'";
    EXPECT_FALSE(error.empty()) << text;
  }
}

TEST(FrameText, CandumpLogLines) {
  CandumpRecord r;
  std::string error;
  ASSERT_TRUE(parse_candump_line("(1436509052.249713) can0 123#DEADBEEF", r, error)) << error;
  EXPECT_EQ(r.seconds, 1436509052);
  EXPECT_EQ(r.microseconds, 249713U);
  EXPECT_EQ(r.interface, "can0");
  EXPECT_EQ(r.frame.id, 0x123U);
  EXPECT_EQ(format_candump_line(r), "(1436509052.249713) can0 123#DEADBEEF");
  ASSERT_TRUE(parse_candump_line("(0000000001.000002) vcan0 123##1DEAD R\n", r, error)) << error;
  EXPECT_EQ(format_candump_line(r), "(0000000001.000002) vcan0 123##1DEAD");
  for (const char* bad : {"1436509052.249713 can0 123#00", "(1436509052.24971) can0 123#00",
                          "(14365x9052.249713) can0 123#00", "(1436509052.249713) can0",
                          "(1436509052.249713)can0 123#00", "(1436509052.249713) can0 123#0",
                          "(1436509052.249713) can0 123#00 extra"}) {
    EXPECT_FALSE(parse_candump_line(bad, r, error)) << bad;
  }
}

TEST(Cannelloni, ByteExactAgainstHandBuiltDatagrams) {
  std::vector<CanFrame> frames = {parse("123#DEADBEEF"), parse("12345678#01"), parse("5A1#R3"),
                                  parse("321##10A0B0C")};
  std::vector<std::uint8_t> wire;
  encode_cannelloni(frames, 0x2A, wire);
  const std::vector<std::uint8_t> expected = {
      0x02, 0x00, 0x2A, 0x00, 0x04,                          // v2, DATA, seq, count 4
      0x00, 0x00, 0x01, 0x23, 0x04, 0xDE, 0xAD, 0xBE, 0xEF,  // SFF, len 4
      0x92, 0x34, 0x56, 0x78, 0x01, 0x01,                    // EFF flag in the id
      0x40, 0x00, 0x05, 0xA1, 0x03,                          // RTR: len = DLC, no data
      0x00, 0x00, 0x03, 0x21, 0x83, 0x01, 0x0A, 0x0B, 0x0C,  // FD: 0x80|len, flags, data
  };
  EXPECT_EQ(wire, expected);
  CannelloniDatagram d;
  ASSERT_EQ(decode_cannelloni(expected, d), CannelloniError::kNone);
  EXPECT_EQ(d.sequence, 0x2A);
  ASSERT_EQ(d.frames.size(), 4U);
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_TRUE(d.frames[i] == frames[i]) << i;
}

TEST(Cannelloni, RejectsMalformedDatagrams) {
  CannelloniDatagram d;
  auto decode = [&](std::vector<std::uint8_t> b) { return decode_cannelloni(b, d); };
  EXPECT_EQ(decode({0x02, 0x00, 0x00, 0x00}), CannelloniError::kTooShort);
  EXPECT_EQ(decode({0x01, 0x00, 0x00, 0x00, 0x00}), CannelloniError::kVersion);
  EXPECT_EQ(decode({0x02, 0x01, 0x00, 0x00, 0x00}), CannelloniError::kOpCode);
  EXPECT_EQ(decode({0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00}), CannelloniError::kTruncated);
  EXPECT_EQ(decode({0x02, 0x00, 0x00, 0x00, 0x01, 0, 0, 1, 0x23, 0x04, 1, 2}),
            CannelloniError::kTruncated);
  EXPECT_EQ(decode({0x02, 0x00, 0x00, 0x00, 0x01, 0, 0, 1, 0x23, 0x09}),
            CannelloniError::kBadLength);
  EXPECT_EQ(decode({0x02, 0x00, 0x00, 0x00, 0x01, 0, 0, 1, 0x23, 0x80 | 9, 0}),
            CannelloniError::kBadLength);
  EXPECT_EQ(decode({0x02, 0x00, 0x00, 0x00, 0x00, 0xFF}), CannelloniError::kTrailing);
  EXPECT_EQ(decode({0x02, 0x00, 0x07, 0x00, 0x00}), CannelloniError::kNone);
  EXPECT_TRUE(d.frames.empty());
}

TEST(LinuxCan, MapsOneToOneOntoKernelStructs) {
  const CanFrame classic = parse("12345678#0102030405060708");
  can_frame k{};
  to_linux(classic, k);
  EXPECT_EQ(k.can_id, 0x12345678U | CAN_EFF_FLAG);
  EXPECT_EQ(k.len, 8);
  EXPECT_EQ(k.data[7], 8);
  EXPECT_TRUE(from_linux(k) == classic);
  const CanFrame fd = parse("123##3000102030405060708090A0B");
  canfd_frame kf{};
  to_linux(fd, kf);
  EXPECT_EQ(kf.len, 12);
  EXPECT_EQ(kf.flags, CANFD_BRS | CANFD_ESI);
  EXPECT_TRUE(from_linux(kf) == fd);
  EXPECT_EQ(sizeof(can_frame), CAN_MTU);
}

TEST(Protocol, Crc8IsSaeJ1850) {
  // The CRC catalogue's check value for CRC-8/SAE-J1850 over "123456789" is 0x4B.
  const char* check = "123456789";
  const auto crc =
      static_cast<std::uint8_t>(crc8_j1850(reinterpret_cast<const std::uint8_t*>(check), 9) ^ 0xFF);
  EXPECT_EQ(crc, 0x4B);
}

TEST(Protocol, CommandRoundTripAndEveryCorruptionIsCaught) {
  const ActuatorProtocol p({3, 100, 7, false});
  std::array<std::int16_t, kMaxChannels> raw{};
  for (unsigned c = 0; c < 7; ++c) raw[c] = static_cast<std::int16_t>(1000 * c - 3000);
  EXPECT_EQ(frames_per_tick(p.config()), 3U);
  for (unsigned g = 0; g < 3; ++g) {
    const CanFrame f = p.encode_command(g, 11, raw);
    EXPECT_EQ(f.id, 0x203U);
    const DecodedFrame d = p.decode(f);
    ASSERT_EQ(d.kind, FrameKind::kCommand);
    ASSERT_EQ(d.error, DecodeError::kNone);
    EXPECT_EQ(d.block.counter, 11);
    EXPECT_EQ(d.block.first_channel, 3 * g);
    EXPECT_EQ(d.block.count, g == 2 ? 1 : 3);
    for (unsigned k = 0; k < d.block.count; ++k) EXPECT_EQ(d.block.raw[k], raw[3 * g + k]);
    // Any single-bit error in the payload is detected by the CRC-8.
    for (unsigned bit = 0; bit < 64; ++bit) {
      CanFrame bad = f;
      bad.data[bit / 8] = static_cast<std::uint8_t>(bad.data[bit / 8] ^ (1U << (bit % 8)));
      EXPECT_NE(p.decode(bad).error, DecodeError::kNone) << "bit " << bit;
    }
  }
  // The same payload on another node's identifier fails: the CRC covers the data ID.
  CanFrame other = p.encode_command(0, 1, raw);
  other.id = 0x204;
  EXPECT_EQ(ActuatorProtocol({4, 100, 7, false}).decode(other).error, DecodeError::kChecksum);
  CanFrame shortf = p.encode_command(0, 1, raw);
  shortf.len = 7;
  EXPECT_EQ(p.decode(shortf).error, DecodeError::kLength);
  CanFrame group = p.encode_command(0, 1, raw);
  group.data[0] = 0x31;  // group 3 of 3
  group.data[7] = frame_crc(group.id, group.data.data(), 7);
  EXPECT_EQ(p.decode(group).error, DecodeError::kRange);
}

TEST(Protocol, FdCommandCarriesAllChannelsInOneFrame) {
  const ActuatorProtocol p({1, 127, 16, true});
  std::array<std::int16_t, kMaxChannels> raw{};
  for (unsigned c = 0; c < 16; ++c) raw[c] = static_cast<std::int16_t>(c * 2000 - 16000);
  const CanFrame f = p.encode_command(0, 255, raw);
  EXPECT_TRUE(f.fd);
  EXPECT_EQ(f.len, kFdPayloadLength);
  EXPECT_EQ(f.id, 0x301U);
  const DecodedFrame d = p.decode(f);
  ASSERT_EQ(d.error, DecodeError::kNone);
  EXPECT_EQ(d.block.count, 16);
  for (unsigned c = 0; c < 16; ++c) EXPECT_EQ(d.block.raw[c], raw[c]);
  // An FD node refuses a classic command and the reverse.
  CanFrame classic = ActuatorProtocol({1, 127, 16, false}).encode_command(0, 0, raw);
  EXPECT_EQ(p.decode(classic).error, DecodeError::kFormat);
}

TEST(Protocol, ServiceFramesRoundTrip) {
  const ActuatorProtocol p({9, 127, 4, false});
  DecodedFrame d = p.decode(p.encode_node_heartbeat(NodeState::kStopped, VentReason::kEstop));
  EXPECT_EQ(d.kind, FrameKind::kNodeHeartbeat);
  EXPECT_EQ(d.state, NodeState::kStopped);
  EXPECT_EQ(d.reason, VentReason::kEstop);
  d = p.decode(ActuatorProtocol::encode_estop(9, 3));
  EXPECT_EQ(d.kind, FrameKind::kEstop);
  EXPECT_EQ(d.target_node, 9);
  CanFrame es = ActuatorProtocol::encode_estop(9, 3);
  es.data[1] = 8;
  EXPECT_EQ(p.decode(es).error, DecodeError::kChecksum);
  d = p.decode(ActuatorProtocol::encode_nmt(NmtCommand::kStart, 0));
  EXPECT_EQ(d.nmt, NmtCommand::kStart);
  CanFrame nmt = ActuatorProtocol::encode_nmt(NmtCommand::kStart, 0);
  nmt.data[0] = 0x55;
  EXPECT_EQ(p.decode(nmt).error, DecodeError::kRange);
  EXPECT_EQ(p.decode(parse("123#00")).kind, FrameKind::kOther);
  EXPECT_EQ(p.decode(parse("00000709#05")).kind, FrameKind::kOther);  // extended id
}

TEST(Protocol, ScalingSaturatesAndRefusesNaN) {
  EXPECT_EQ(to_raw(0.5), 5000);
  EXPECT_EQ(to_raw(-0.00005), -1);  // round half away from zero
  EXPECT_EQ(to_raw(10.0), 32767);
  EXPECT_EQ(to_raw(-10.0), -32768);
  EXPECT_EQ(to_raw(std::nan("")), 0);
  EXPECT_STREQ(validate({1, 1, 4, false}), "host id must differ from the node id");
  EXPECT_STREQ(validate({0, 2, 4, false}), "node id must be 1..127");
  EXPECT_STREQ(validate({1, 2, 17, false}), "channels must be 1..16");
  EXPECT_STREQ(validate({1, 2, 16, true}), "");
}

TEST(BusError, DecodesKernelErrorClasses) {
  BusErrorEvent e = decode_error_frame(make_error_frame(kErrBusOff));
  EXPECT_TRUE(e.valid && e.bus_off);
  e = decode_error_frame(make_error_frame(kErrController | kErrCounters, kCtrlTxPassive, 128, 3));
  EXPECT_TRUE(e.error_passive);
  EXPECT_EQ(e.tx_errors, 128);
  EXPECT_EQ(describe(e), "error-passive, tx errors 128 rx errors 3");
  e = decode_error_frame(make_error_frame(kErrRestarted));
  EXPECT_TRUE(e.restarted);
  e = decode_error_frame(make_error_frame(kErrController, kCtrlActive));
  EXPECT_TRUE(e.back_to_active);
  CanFrame bad = make_error_frame(kErrBusOff);
  bad.len = 4;
  EXPECT_FALSE(decode_error_frame(bad).valid);
  EXPECT_FALSE(decode_error_frame(parse("123#00")).valid);
}

}  // namespace
}  // namespace swimbench::drivers
