#pragma once
// A trial's measurement from its tracked frames, the same for every way of running one (in one
// process on the simulated plant, or over LCM against the plant's nodes or the tank): the
// displacement per cycle (averaged over start phases), the phase-averaged curvature field (phases
// from the plan's own cycle start), its cost with the model's metric, the efficiency and their
// spread over cycles. Too few valid frames, a cycle not covered or a phase with no frame make the
// trial invalid with the reason.
#include <vector>

#include "swimbench/bench/trial/trial_spec.hpp"
#include "swimbench/vision/body_tracker.hpp"

namespace swimbench::bench {

// `tracked`: every frame of the measured window (valid or not) with times on the plan's clock,
// `measure_t0` the start of the first measured cycle, `max_gap` the longest gap a pose may be
// interpolated across (seconds). Fills r.frames, valid_frames, displacement, measured_field, cost,
// efficiency, valid, reason and the per-cycle vectors.
void measure_trial(const std::vector<vision::TrackedFrame>& tracked, double measure_t0,
                   const TrialSpec& spec, double max_gap, double body_length,
                   const optimizer::FluidModel& model_fluid, TrialResult& r);

}  // namespace swimbench::bench
