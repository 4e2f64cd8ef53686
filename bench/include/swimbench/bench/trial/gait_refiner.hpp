#pragma once
// Measured, derivative-free refinement of a gait around its open-loop form: NLopt's BOBYQA in a
// small subspace (each shape variable's amplitude scale, and each later one's phase relative to
// the first: the directions in which an actuator's travelling wave is tuned), each point one trial,
// trusted by measured efficiency alone. Trials come from a callback, so the same search runs on the
// simulated plant or the tank. Resumable: a search with the same start replays the same points, so
// a caller that returns stored measurements for trials already made continues exactly where a
// killed run stopped.
#include <functional>
#include <vector>

#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {

// The gait at subspace point p = (scale_0, ..., scale_{m-1}, phase_1, ..., phase_{m-1} in
// cycles): 2m - 1 numbers for m shape variables. Each harmonic order h in `harmonics` adds 2m
// more, (c_0, s_0, ..., c_{m-1}, s_{m-1}): variable i's waveform gains
// A_i (c_i cos(h theta_i) + s_i sin(h theta_i)), where A_i cos(theta_i) is the start's
// fundamental, so that the search can change a waveform's shape, not only its size and timing.
optimizer::GaitFile gait_at(const optimizer::GaitFile& start, const std::vector<double>& p,
                            const std::vector<int>& harmonics = {});
std::vector<double> open_loop_point(const optimizer::GaitFile& start,
                                    const std::vector<int>& harmonics = {});

struct RefineStep {
  bool valid = false;
  double efficiency = 0.0;    // measured, signed
  double spread = 0.0;        // its standard error, from the trial's cycles (0: not known)
  double displacement = 0.0;  // measured per cycle, signed (what the floor is compared with)
};

struct RefineResult {
  std::vector<double> best;  // subspace point
  double best_efficiency = 0.0;
  int trials = 0;
};

// Runs at most `budget` trials, the first at the open-loop point, whose direction of travel (the
// sign of its efficiency) is the one improved. An invalid trial is never a number to the search:
// it gets the worst efficiency seen so far, and never becomes the best. `known_start`: the start
// was measured already (it is the best trial of an earlier stage), so it costs no trial. An
// exception from `trial` stops the search and is rethrown; `Stop` ends it quietly.
struct RefineStop {};
// `harmonics`: the harmonic orders whose coefficients are searched too (gait_at).
RefineResult refine_gait(const optimizer::GaitFile& start, int budget,
                         const std::function<RefineStep(const std::vector<double>& point)>& trial,
                         const RefineStep* known_start = nullptr,
                         const std::vector<int>& harmonics = {});

// The same search by Bayesian optimisation: a Gaussian-process surrogate of the measured
// efficiency over the same subspace and bounds, each trial's own spread its noise, the next
// point the one of greatest expected improvement. Deterministic in the measurements (resumable
// like refine_gait).
RefineResult refine_gait_bayes(
    const optimizer::GaitFile& start, int budget,
    const std::function<RefineStep(const std::vector<double>& point)>& trial,
    const RefineStep* known_start = nullptr, const std::vector<int>& harmonics = {});

// The same subspace and bounds by COBYLA, with the displacement floor a constraint on each
// trial's measured displacement instead of a penalty on its efficiency (floor <= 0: none): the
// best is the most efficient valid trial that swam the floor. Deterministic in the measurements
// (resumable like refine_gait).
RefineResult refine_gait_constrained(
    const optimizer::GaitFile& start, int budget,
    const std::function<RefineStep(const std::vector<double>& point)>& trial, double floor,
    const RefineStep* known_start = nullptr, const std::vector<int>& harmonics = {});

// The subspace's bounds (lower, upper): each amplitude scale 0.5 to 1.5, each phase +-0.15 cycle,
// each harmonic coefficient +-0.15 (of the fundamental's amplitude).
std::pair<std::vector<double>, std::vector<double>> refine_bounds(
    std::size_t shape_variables, const std::vector<int>& harmonics = {});

}  // namespace swimbench::bench
