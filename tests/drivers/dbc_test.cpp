// The encoder agrees with docs/swimbench.dbc: every frame's identifier, length and every signal's
// position, sign, scale and unit, read from the DBC by an independent reader.
#include <gtest/gtest.h>

#include <random>

#include "dbc_reader.hpp"
#include "swimbench/drivers/actuator_protocol.hpp"

namespace swimbench::drivers {
namespace {

using test::DbcMessage;
using test::physical;
using test::raw_signal;

const std::map<std::uint32_t, DbcMessage>& dbc() {
  static const auto m = test::read_dbc(SWIMBENCH_DOCS_DIR "/swimbench.dbc");
  return m;
}

std::array<std::int16_t, kMaxChannels> random_raw(std::mt19937& rng) {
  std::uniform_int_distribution<int> d(-32768, 32767);
  std::array<std::int16_t, kMaxChannels> raw{};
  for (auto& r : raw) r = static_cast<std::int16_t>(d(rng));
  return raw;
}

TEST(Dbc, EveryProtocolFrameIsDescribedWithItsLength) {
  const ProtocolConfig classic{1, 127, 16, false};
  const ProtocolConfig fd{1, 127, 16, true};
  const ActuatorProtocol p(classic), q(fd);
  const std::array<std::int16_t, kMaxChannels> zeros{};
  const std::array<ChannelState, kMaxChannels> states{};
  const CanFrame frames[] = {ActuatorProtocol::encode_nmt(NmtCommand::kStart, 1),
                             ActuatorProtocol::encode_estop(1, 0),
                             p.encode_emcy({}),
                             p.encode_status(0, 0, zeros, states),
                             p.encode_command(0, 0, zeros),
                             q.encode_status(0, 0, zeros, states),
                             q.encode_command(0, 0, zeros),
                             p.encode_power(0, 0, zeros),
                             q.encode_power(0, 0, zeros),
                             p.encode_node_heartbeat(NodeState::kOperational, VentReason::kNone),
                             p.encode_host_heartbeat()};
  EXPECT_EQ(dbc().size(), std::size(frames));
  for (const CanFrame& f : frames) {
    const auto it = dbc().find(f.arbitration_id());
    ASSERT_NE(it, dbc().end()) << "frame 0x" << std::hex << f.arbitration_id() << " not in DBC";
    EXPECT_EQ(it->second.length, f.len) << it->second.name;
  }
}

TEST(Dbc, ClassicCommandSignalsMatchTheEncoder) {
  std::mt19937 rng(7);
  const ActuatorProtocol p({1, 127, 16, false});
  const DbcMessage& m = dbc().at(0x201);
  for (int trial = 0; trial < 50; ++trial) {
    const auto raw = random_raw(rng);
    const auto counter = static_cast<std::uint8_t>(trial % 16);
    for (unsigned g = 0; g < frames_per_tick(p.config()); ++g) {
      const CanFrame f = p.encode_command(g, counter, raw);
      EXPECT_EQ(raw_signal(m.signal("Group"), f.data.data()), g);
      EXPECT_EQ(raw_signal(m.signal("Counter"), f.data.data()), counter);
      for (unsigned k = 0; k < 3 && 3 * g + k < 16; ++k) {
        const unsigned c = 3 * g + k;
        const auto& s = m.signal("Setpoint_" + std::to_string(c));
        EXPECT_EQ(s.mux_value, static_cast<int>(g));
        EXPECT_EQ(s.unit, "norm");
        EXPECT_DOUBLE_EQ(physical(s, f.data.data()), raw[c] * 1e-4);
      }
      const auto& crc = m.signal("CRC_g" + std::to_string(g));
      EXPECT_EQ(raw_signal(crc, f.data.data()), frame_crc(f.id, f.data.data(), 7));
    }
  }
}

TEST(Dbc, PowerSignalsMatchTheEncoderAndTheDecoder) {
  std::mt19937 rng(9);
  for (bool is_fd : {false, true}) {
    const ActuatorProtocol p({1, 127, 16, is_fd});
    const DbcMessage& m = dbc().at(is_fd ? 0x481 : 0x381);
    const auto raw = random_raw(rng);
    for (unsigned g = 0; g < frames_per_tick(p.config()); ++g) {
      const CanFrame f = p.encode_power(g, 5, raw);
      const DecodedFrame d = p.decode(f);
      ASSERT_EQ(d.kind, FrameKind::kPower);
      ASSERT_EQ(d.error, DecodeError::kNone);
      for (unsigned k = 0; k < d.block.count; ++k) {
        const unsigned c = d.block.first_channel + k;
        const auto& s = m.signal("Power_" + std::to_string(c));
        EXPECT_EQ(s.unit, "W");
        EXPECT_DOUBLE_EQ(physical(s, f.data.data()), raw[c] * kPowerScale);
        EXPECT_EQ(d.block.raw[k], raw[c]);
      }
    }
  }
}

TEST(Dbc, ClassicStatusSignalsMatchTheEncoder) {
  std::mt19937 rng(8);
  const ActuatorProtocol p({1, 127, 16, false});
  const DbcMessage& m = dbc().at(0x181);
  std::uniform_int_distribution<int> st(0, 3);
  const auto raw = random_raw(rng);
  std::array<ChannelState, kMaxChannels> states{};
  for (auto& s : states) s = static_cast<ChannelState>(st(rng));
  for (unsigned g = 0; g < 6; ++g) {
    const CanFrame f = p.encode_status(g, 9, raw, states);
    EXPECT_EQ(raw_signal(m.signal("Group"), f.data.data()), g);
    for (unsigned k = 0; k < 3 && 3 * g + k < 16; ++k) {
      const unsigned c = 3 * g + k;
      EXPECT_DOUBLE_EQ(physical(m.signal("Measured_" + std::to_string(c)), f.data.data()),
                       raw[c] * 1e-4);
      EXPECT_EQ(raw_signal(m.signal("State_" + std::to_string(c)), f.data.data()),
                static_cast<int>(states[c]));
    }
  }
}

TEST(Dbc, FdFramesMatchTheEncoder) {
  std::mt19937 rng(9);
  const ActuatorProtocol p({1, 127, 16, true});
  const auto raw = random_raw(rng);
  std::array<ChannelState, kMaxChannels> states{};
  for (unsigned c = 0; c < 16; ++c) states[c] = static_cast<ChannelState>(c % 4);
  const CanFrame cmd = p.encode_command(0, 200, raw);
  const CanFrame status = p.encode_status(0, 77, raw, states);
  const DbcMessage& mc = dbc().at(0x301);
  const DbcMessage& ms = dbc().at(0x281);
  EXPECT_EQ(raw_signal(mc.signal("Counter"), cmd.data.data()), 200);
  EXPECT_EQ(raw_signal(mc.signal("Channels"), cmd.data.data()), 16);
  EXPECT_EQ(raw_signal(mc.signal("CRC"), cmd.data.data()), frame_crc(cmd.id, cmd.data.data(), 47));
  EXPECT_EQ(raw_signal(ms.signal("Counter"), status.data.data()), 77);
  for (unsigned c = 0; c < 16; ++c) {
    EXPECT_DOUBLE_EQ(physical(mc.signal("Setpoint_" + std::to_string(c)), cmd.data.data()),
                     raw[c] * 1e-4);
    EXPECT_DOUBLE_EQ(physical(ms.signal("Measured_" + std::to_string(c)), status.data.data()),
                     raw[c] * 1e-4);
    EXPECT_EQ(raw_signal(ms.signal("State_" + std::to_string(c)), status.data.data()),
              static_cast<int>(c % 4));
  }
}

TEST(Dbc, ServiceFramesMatchTheEncoder) {
  const ActuatorProtocol p({1, 127, 6, false});
  const CanFrame nmt = ActuatorProtocol::encode_nmt(NmtCommand::kResetNode, 5);
  EXPECT_EQ(raw_signal(dbc().at(0).signal("Command"), nmt.data.data()), 0x81);
  EXPECT_EQ(raw_signal(dbc().at(0).signal("TargetNode"), nmt.data.data()), 5);
  const CanFrame es = ActuatorProtocol::encode_estop(1, 42);
  EXPECT_EQ(raw_signal(dbc().at(1).signal("Magic"), es.data.data()), 229);
  EXPECT_EQ(raw_signal(dbc().at(1).signal("Counter"), es.data.data()), 42);
  EXPECT_EQ(raw_signal(dbc().at(1).signal("CRC"), es.data.data()), frame_crc(1, es.data.data(), 3));
  EmcyMessage e;
  e.code = kEmcyHeartbeat;
  e.error_register = 1;
  e.channel = 4;
  e.reason = VentReason::kHostHeartbeatLost;
  e.detail = 0xBEEF;
  const CanFrame em = p.encode_emcy(e);
  const DbcMessage& me = dbc().at(0x81);
  EXPECT_EQ(raw_signal(me.signal("ErrorCode"), em.data.data()), 0x8130);
  EXPECT_EQ(raw_signal(me.signal("Channel"), em.data.data()), 4);
  EXPECT_EQ(raw_signal(me.signal("Reason"), em.data.data()), 1);
  EXPECT_EQ(raw_signal(me.signal("Detail"), em.data.data()), 0xBEEF);
  const CanFrame hb = p.encode_node_heartbeat(NodeState::kPreOperational, VentReason::kEstop);
  EXPECT_EQ(raw_signal(dbc().at(0x701).signal("State"), hb.data.data()), 0x7F);
  EXPECT_EQ(raw_signal(dbc().at(0x701).signal("VentReason"), hb.data.data()), 3);
  EXPECT_EQ(raw_signal(dbc().at(0x77F).signal("State"), p.encode_host_heartbeat().data.data()), 5);
}

}  // namespace
}  // namespace swimbench::drivers
