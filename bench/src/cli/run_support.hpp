#pragma once
// Shared by `run` and `demo`: the e-stop sources of a terminal session and the experiment's run
// with its summary table.
#include <atomic>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/experiment.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {

class LcmEstopListener;

// Ctrl-C, SIGTERM, on a terminal `e` + Enter, and ESTOP on LCM when given a provider URL.
class EstopSources {
 public:
  EstopSources(bool keyboard, const std::string& lcm_url, bool listen_lcm);
  ~EstopSources();
  EstopSources(const EstopSources&) = delete;
  EstopSources& operator=(const EstopSources&) = delete;
  std::string poll();  // empty while nobody asked

 private:
  std::thread keyboard_;
  std::unique_ptr<LcmEstopListener> lcm_;
  std::atomic<bool> quit_{false};
  std::mutex mutex_;
  std::string reason_;
};

void print_progress(const TrialProgress& p);

// Runs the experiment, prints the summary table; 0, or 3 when stopped by an e-stop.
struct RunRequest {
  std::string config;
  std::filesystem::path out;
  bool resume = false;
  ExperimentOverrides overrides;
  // Where trials run: in this process on the simulated plant; over LCM against the simulated
  // set's nodes (plant, actuate, track); over LCM against the tank's (actuate, track).
  enum class Target { InProcess, SimulatedNodes, Tank } target = Target::InProcess;
  bool listen_lcm = false;  // also stop on ESTOP (always when the trials run over LCM)
  std::string lcm_url;      // empty: LCM_DEFAULT_URL
};

// Runs the experiment, prints the summary table; 0, or 3 when stopped by an e-stop.
int run_and_summarise(const RunRequest& request, std::ostream& os);

// Bad configuration or files: 2 with the message; a store or experiment mismatch: 1.
template <class F>
int guarded_run(const char* who, F&& f) {
  try {
    return f();
  } catch (const ConfigError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    return 2;
  } catch (const optimizer::GaitFileError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    return 2;
  } catch (const ExperimentError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    return 2;
  } catch (const TrialStoreError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace swimbench::bench
