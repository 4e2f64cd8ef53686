// Arbitrary bytes as `optimize --init FILE`: the reader, then the search's start for one of the
// catalog's swimmers (picked by the input's length, so that every swimmer sees every gait), its
// decision variables, and the start's evaluation at a small resolution. Every input must end in
// a start or a named refusal (GaitFileError, std::invalid_argument and its EvaluationRefused):
// anything else, or a start whose variables or evaluation are not finite, stops the fuzzer.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "swimbench/optimizer/design_variables.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"
#include "swimbench/optimizer/swimmer_catalog.hpp"

using namespace swimbench::optimizer;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::array<const char*, 5> kSwimmers = {"three-link", "serpenoid", "modes:2",
                                                       "modes:3", "flexible"};
  const auto doc = nlohmann::json::parse(data, data + size, nullptr, false);
  if (doc.is_discarded()) return 0;
  try {
    const GaitFile file = parse_gait_json(doc, "fuzz.json");
    const SwimmerKind kind = parse_swimmer(kSwimmers[size % kSwimmers.size()], 6);
    const GaitFile start = start_from_init(kind, file.fluid, 6, file, 8);
    const DesignVariables vars(start, free_modes(kind));
    const Eigen::VectorXd x = vars.initial();
    if (!x.allFinite()) std::abort();
    const GaitFile back = vars.to_file(x);
    EvaluationOptions o;
    o.time_samples = 8;
    o.bracket_time_samples = 4;
    o.radial_points = 1;
    o.tolerance = 1e-6;
    const Evaluation e = evaluate(SwimmerModel(back.modes, back.fluid, 8), back.make_gait(), o);
    if (!std::isfinite(e.cost) || !std::isfinite(e.efficiency)) std::abort();
  } catch (const GaitFileError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
