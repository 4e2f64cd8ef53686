#pragma once
// The swimmers the optimiser knows, and their starting designs as in the paper: the circle in
// shape space for three-link and serpenoid, the best lower-order optimum for the others.
#include <optional>
#include <string>
#include <vector>

#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::optimizer {

struct SwimmerKind {
  enum class Family { ThreeLink, Serpenoid, Modes, Flexible } family;
  int modes = 2;  // shape modes of the swimmer
  std::string name;
  bool design_is_free() const { return family == Family::Modes; }
};

// "three-link", "serpenoid", "modes:N" (N >= 1), "flexible"; throws std::invalid_argument.
SwimmerKind parse_swimmer(const std::string& name, int control_points = 10);

// The starting design and gait; `seed` (an optimum of a lower-order swimmer) is converted when
// given. Throws std::invalid_argument when the seed does not fit.
GaitFile starting_design(const SwimmerKind& kind, const FluidModel& fluid, int control_points,
                         const std::optional<GaitFile>& seed = std::nullopt);

// Which modes' control points are decision variables.
std::vector<bool> free_modes(const SwimmerKind& kind);

// Checks that an --init file fits the swimmer (mode count and types); throws with the reason.
void check_fits(const SwimmerKind& kind, const GaitFile& init);

// `optimize --init`: the search's start from a gait file, in `fluid` at `segments` links. A start
// no body can take (EvaluationRefused) or one that does not fit the swimmer
// (std::invalid_argument) is refused here, before the search spends its budget.
GaitFile start_from_init(const SwimmerKind& kind, const FluidModel& fluid, int control_points,
                         GaitFile init, int segments);

}  // namespace swimbench::optimizer
