// Arbitrary bytes as a stream of LCM messages into the code that consumes them: each chunk is a
// type selector byte, a little-endian 16-bit length and the message. GAIT_PLAN into the actuate
// node's plan check, ACTUATOR_COMMAND into its command check, BODY_STATE into the frame the bench
// measures with, CAMERA into the tracker's image decoder (one per stream, as in a node), the
// rest decoded as the nodes decode them. Every message must end decoded and taken, or refused:
// a crash, a sanitizer report, an escaping exception, or a taken message with a number the
// consumer could not use stops the fuzzer.
#include <cmath>
#include <cstdlib>
#include <swimbench_lcm/actuator_command_t.hpp>
#include <swimbench_lcm/actuator_status_t.hpp>
#include <swimbench_lcm/body_state_t.hpp>
#include <swimbench_lcm/camera_image_t.hpp>
#include <swimbench_lcm/estop_t.hpp>
#include <swimbench_lcm/gait_plan_t.hpp>
#include <swimbench_lcm/node_status_t.hpp>
#include <swimbench_lcm/plant_reset_t.hpp>
#include <swimbench_lcm/plant_truth_t.hpp>
#include <swimbench_lcm/trial_progress_t.hpp>
#include <swimbench_lcm/trial_result_t.hpp>

#include "nodes/actuator_command_message.hpp"
#include "nodes/body_state_message.hpp"
#include "nodes/gait_plan_message.hpp"
#include "nodes/message_decode.hpp"
#include "swimbench/bench/nodes/lcm_frame_source.hpp"

namespace b = swimbench::bench;

namespace {

template <class Message>
void decode_only(const std::uint8_t* data, std::size_t size) {
  Message m;
  b::decode_message(m, data, size);
}

void take_plan(const std::uint8_t* data, std::size_t size) {
  swimbench_lcm::gait_plan_t m;
  if (!b::decode_message(m, data, size)) return;
  b::GaitPlan plan;
  if (!b::from_message(m, plan).empty()) return;
  if (!(plan.period_s > 0) || !std::isfinite(plan.period_s) || plan.cycles < 0) std::abort();
}

void take_command(const std::uint8_t* data, std::size_t size) {
  swimbench_lcm::actuator_command_t m;
  if (!b::decode_message(m, data, size)) return;
  if (!b::command_refusal(m, 3, 1700000000000000).empty()) return;
  for (double v : m.setpoint)
    if (!std::isfinite(v)) std::abort();
}

void take_body(const std::uint8_t* data, std::size_t size) {
  swimbench_lcm::body_state_t m;
  if (!b::decode_message(m, data, size)) return;
  const auto f = b::tracked_frame(m, 0.0);
  if (!f.valid) return;
  if (f.backbone.size() < 3 || f.curvature.size() != f.backbone.size()) std::abort();
  for (const auto& p : f.backbone)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
  for (double k : f.curvature)
    if (!std::isfinite(k)) std::abort();
}

void take_image(b::CameraImageDecoder& camera, const std::uint8_t* data, std::size_t size) {
  bool ok = false;
  const auto f = camera.decode(data, size, ok);
  if (ok && f.image.empty()) std::abort();
  if (!std::isfinite(f.t)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  b::CameraImageDecoder camera;
  std::size_t at = 0;
  while (at + 3 <= size) {
    const int kind = data[at] % 11;
    const std::size_t length =
        std::min<std::size_t>(data[at + 1] | (data[at + 2] << 8), size - at - 3);
    const std::uint8_t* m = data + at + 3;
    at += 3 + length;
    switch (kind) {
      case 0:
        take_plan(m, length);
        break;
      case 1:
        take_command(m, length);
        break;
      case 2:
        take_body(m, length);
        break;
      case 3:
        take_image(camera, m, length);
        break;
      case 4:
        decode_only<swimbench_lcm::plant_reset_t>(m, length);
        break;
      case 5:
        decode_only<swimbench_lcm::actuator_status_t>(m, length);
        break;
      case 6:
        decode_only<swimbench_lcm::plant_truth_t>(m, length);
        break;
      case 7:
        decode_only<swimbench_lcm::node_status_t>(m, length);
        break;
      case 8:
        decode_only<swimbench_lcm::estop_t>(m, length);
        break;
      case 9:
        decode_only<swimbench_lcm::trial_result_t>(m, length);
        break;
      default:
        decode_only<swimbench_lcm::trial_progress_t>(m, length);
        break;
    }
  }
  return 0;
}
