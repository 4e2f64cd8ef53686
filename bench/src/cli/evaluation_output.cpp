#include "evaluation_output.hpp"

#include <cstdio>
#include <string>

namespace swimbench::bench {

using namespace swimbench::optimizer;

namespace {
std::string fmt(const char* f, double a, double b, double c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
std::string num(double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%11.6f", a);
  return buf;
}
}  // namespace

void print_evaluation(std::ostream& os, const Evaluation& e, const GaitFile& file) {
  std::string modes;
  for (const auto& m : file.modes) modes += (modes.empty() ? "" : ", ") + m.describe();
  os << "  swimmer       " << file.fluid.name() << " Re, ";
  if (file.fluid.re == Regime::Low)
    os << "drag ratio " << file.fluid.drag_ratio;
  else
    os << "slenderness " << file.fluid.slenderness;
  os << "; " << file.modes.size() << " modes: " << modes << "\n";
  os << "  segments      " << e.segments << ", time samples " << e.time_samples << ", "
     << e.integration_steps << " integration steps\n";
  os << "                          x            y        theta\n";
  os << "  displacement  "
     << fmt("%11.6f  %11.6f  %11.6f", e.displacement.x(), e.displacement.y(),
            e.displacement.theta())
     << "   (L per cycle, exact)\n";
  os << "  lie bracket   "
     << fmt("%11.6f  %11.6f  %11.6f", e.lie_bracket_estimate.x(), e.lie_bracket_estimate.y(),
            e.lie_bracket_estimate.theta())
     << "   (estimate)\n";
  os << "  cost S        " << num(e.cost) << "\n";
  os << "  efficiency    " << num(e.efficiency) << "   (|" << to_string(e.direction) << "| / S)\n";
}

}  // namespace swimbench::bench
