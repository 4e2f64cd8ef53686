#pragma once
// The e-stop over LCM: a listener on ESTOP for a running experiment (its own thread, so that a
// trial polling it every millisecond never blocks), and the publisher `swimbench estop` uses.
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

namespace lcm {
class LCM;
}

namespace swimbench::bench {

class LcmEstopListener {
 public:
  // Throws std::runtime_error when the provider does not start (no multicast route, say).
  explicit LcmEstopListener(const std::string& url);
  ~LcmEstopListener();
  LcmEstopListener(const LcmEstopListener&) = delete;
  LcmEstopListener& operator=(const LcmEstopListener&) = delete;
  std::string poll();  // empty until an ESTOP arrived; then its description, for good

 private:
  std::unique_ptr<lcm::LCM> lcm_;
  std::thread thread_;
  std::atomic<bool> quit_{false};
  std::mutex mutex_;
  std::string reason_;
};

// Publishes one ESTOP; 0 when sent.
int publish_estop(const std::string& url, const std::string& source, const std::string& reason);

}  // namespace swimbench::bench
