#pragma once
// A recorded LCM session (an lcm-logger log) published again, with its timing or scaled.
#include <string>
#include <vector>

namespace swimbench::bench {

struct ReplayOptions {
  std::string log, lcm_url;
  std::vector<std::string> channels;
  double speed = 1.0;  // 0: as fast as the reader goes
  double skip = 0;     // seconds of the log to skip at the start
};

// Publishes the log; 1 when part of it was damaged (skipped and reported on stderr, every good
// event still published). Throws LcmLogError for a file that is not a log.
int run_replay(const ReplayOptions& o);

}  // namespace swimbench::bench
