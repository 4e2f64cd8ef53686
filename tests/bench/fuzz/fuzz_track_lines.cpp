// Arbitrary bytes as a track file (`swimbench measure TRACK --period T`): every line read as a
// frame or refused and counted, then the frames measured with a period taken from the input's
// first byte. The reader must keep frames in order with finite numbers; the measure must end
// with finite numbers or a reason, or refuse the period (std::invalid_argument). Anything else
// stops the fuzzer.
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "swimbench/vision/track_input.hpp"
#include "swimbench/vision/track_summary.hpp"

namespace {

namespace vis = swimbench::vision;

void check_frames(const vis::TrackFile& f) {
  if (f.refused < 0 || f.refused > f.lines) std::abort();
  if (static_cast<long>(f.frames.size()) + f.refused != f.lines) std::abort();
  for (std::size_t i = 0; i < f.frames.size(); ++i) {
    const vis::TrackedFrame& fr = f.frames[i];
    if (!std::isfinite(fr.t) ||
        (i > 0 && (fr.t < f.frames[i - 1].t || fr.frame <= f.frames[i - 1].frame)))
      std::abort();
    if (fr.valid && (fr.backbone.size() < 2 || fr.curvature.size() != fr.backbone.size() ||
                     !std::isfinite(fr.body.centre.x) || !std::isfinite(fr.body.heading)))
      std::abort();
  }
}

void check_summary(const vis::TrackSummary& s) {
  const vis::CycleDisplacement& d = s.per_cycle;
  if (d.valid && !(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.theta)))
    std::abort();
  if (!d.valid && d.reason.empty()) std::abort();
  for (double x : s.cycle_x)
    if (!std::isfinite(x)) std::abort();
  for (double k : s.curvature_amplitude)
    if (!std::isfinite(k) || k < 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  const vis::TrackFile f = vis::read_track_lines(in);
  check_frames(f);
  vis::TrackSummaryOptions o;
  o.period = data[0] == 0 ? 0.0 : std::ldexp(static_cast<double>(data[0]), -6);  // 0 to 4 s
  o.phase_bins = 2 + data[0] % 40;
  try {
    check_summary(vis::summarise_track(f.frames, o));
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
