#pragma once
// Reads the swimbench.track/1 JSON Lines that `swimbench track` writes (formats.md) back into
// tracked frames, so that a recorded trial can be measured again offline. A line that is not a
// frame, or not the next one, is refused with its line number and counted; the lines around it
// are still read.
#include <istream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "swimbench/vision/body_tracker.hpp"

namespace swimbench::vision {

// Why one line is not a tracked frame, naming the field where there is one.
struct TrackLineError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One line as a frame. Positions and curvature must be finite and physically possible (a tank
// plane within a kilometre, curvature under 1e6 /m), the backbone 2 to 100000 points with as
// many curvatures; an invalid frame needs only `frame`, `t` and `valid`.
TrackedFrame parse_track_line(std::string_view line);

struct TrackFile {
  std::vector<TrackedFrame> frames;   // the lines read, in file order
  long lines = 0;                     // non-blank lines
  long refused = 0;                   // lines not read (each in `refusals`, up to the first 20)
  std::vector<std::string> refusals;  // "line N: why"
};

// Every line of `in`. Besides what parse_track_line refuses: a frame number not above the last
// read, a time before it, a valid frame with another number of backbone points than the first
// valid frame, a line over 16 MiB.
TrackFile read_track_lines(std::istream& in);

}  // namespace swimbench::vision
