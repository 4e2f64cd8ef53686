#pragma once
// One line of the swimbench.track/1 JSON Lines output (formats.md) for a tracked frame.
#include <string>

#include "swimbench/vision/body_tracker.hpp"

namespace swimbench::vision {

std::string track_json_line(const TrackedFrame& frame);

}  // namespace swimbench::vision
