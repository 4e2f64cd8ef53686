#pragma once
// What a trial was for, one of a closed set; its text form (the store's `kind` column, the
// progress line, the report) is written here once.
#include <string_view>

namespace swimbench::bench {

enum class TrialKind {
  kOpenLoop,      // the model's optimum as it is
  kIdentify,      // an identification stroke (one actuator on its harmonics)
  kModelRefit,    // a plan on the identified response
  kRefine,        // a measured step of the refiner
  kPlantOptimum,  // the grading trial: the plant simulation's own optimum
  kUnknown,       // a kind this version does not know (a store from another)
};

inline const char* describe(TrialKind k) {
  switch (k) {
    case TrialKind::kOpenLoop:
      return "open-loop";
    case TrialKind::kIdentify:
      return "identify";
    case TrialKind::kModelRefit:
      return "model-refit";
    case TrialKind::kRefine:
      return "refine";
    case TrialKind::kPlantOptimum:
      return "plant-optimum";
    case TrialKind::kUnknown:
      break;
  }
  return "unknown";
}

inline TrialKind trial_kind(std::string_view text) {
  for (TrialKind k : {TrialKind::kOpenLoop, TrialKind::kIdentify, TrialKind::kModelRefit,
                      TrialKind::kRefine, TrialKind::kPlantOptimum})
    if (text == describe(k)) return k;
  return TrialKind::kUnknown;
}

}  // namespace swimbench::bench
