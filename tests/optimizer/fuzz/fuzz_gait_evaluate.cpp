// Arbitrary bytes as a gait file: the reader, then (when it reads) the evaluation at a small
// resolution. Every input must end in a result or a named refusal (GaitFileError from the reader,
// EvaluationRefused or std::invalid_argument from the model), and a result is finite: anything
// else (a crash, a sanitizer report, an unnamed exception, a NaN efficiency) stops the fuzzer.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"

using namespace swimbench::optimizer;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto doc = nlohmann::json::parse(data, data + size, nullptr, false);
  if (doc.is_discarded()) return 0;
  GaitFile file;
  try {
    file = parse_gait_json(doc, "fuzz.json");
  } catch (const GaitFileError&) {
    return 0;
  }
  try {
    const SwimmerModel model(file.modes, file.fluid, 8);
    EvaluationOptions o;
    o.time_samples = 8;
    o.bracket_time_samples = 4;
    o.radial_points = 1;
    o.tolerance = 1e-6;
    const Evaluation e = evaluate(model, file.make_gait(), o);
    if (!std::isfinite(e.cost) || !std::isfinite(e.efficiency) ||
        !std::isfinite(e.displacement.x()) || !std::isfinite(e.displacement.theta()))
      std::abort();
  } catch (const EvaluationRefused&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
