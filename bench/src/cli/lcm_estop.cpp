#include "lcm_estop.hpp"

#include <lcm/lcm-cpp.hpp>
#include <stdexcept>
#include <swimbench_lcm/estop_t.hpp>

#include "../nodes/estop_message.hpp"
#include "../nodes/node_support.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/drivers/can_transport.hpp"

namespace swimbench::bench {

LcmEstopListener::LcmEstopListener(const std::string& url) : lcm_(std::make_unique<lcm::LCM>(url)) {
  if (!lcm_->good())
    throw std::runtime_error("LCM provider did not start (is there a multicast route?)");
  thread_ = std::thread([this] {
    node::Subscriptions subs(lcm_->getUnderlyingLCM());
    subs.add<swimbench_lcm::estop_t>(
        node::channel("ESTOP").c_str(),
        [this](const swimbench_lcm::estop_t& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (reason_.empty())
            reason_ = "e-stop (LCM ESTOP from " + (m.source.empty() ? "?" : m.source) +
                      (m.reason.empty() ? "" : ": " + m.reason) + ")";
        },
        [this] {
          std::lock_guard<std::mutex> lock(mutex_);
          if (reason_.empty()) reason_ = "e-stop (an undecodable message on ESTOP)";
        });
    while (!quit_) lcm_handle_timeout(lcm_->getUnderlyingLCM(), 50);
  });
}

LcmEstopListener::~LcmEstopListener() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
}

std::string LcmEstopListener::poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  return reason_;
}

int publish_estop(const std::string& url, const std::string& source, const std::string& reason) {
  lcm::LCM lcm(url);
  if (!lcm.good()) return 1;
  return node::publish_estop(lcm.getUnderlyingLCM(), source, reason) ? 0 : 1;
}

}  // namespace swimbench::bench
