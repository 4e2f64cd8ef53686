#include "next_build_section.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "figure_html.hpp"

namespace swimbench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string number(const json& v, const char* format = "%.4g") {
  if (!v.is_number()) return "&ndash;";
  char b[64];
  std::snprintf(b, sizeof b, format, v.get<double>());
  return b;
}

// Each actuator's preferred curvature per unit setpoint along the body (tail left), the built
// robot's dashed and the proposal's solid, as an inline SVG.
std::string profiles_svg(const json& profiles) {
  const int w = 640, h = 180, pad = 30;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
    << "\" role=\"img\"><rect width=\"100%\" height=\"100%\" fill=\"white\"/>";
  double top = 1e-9;
  for (const char* key : {"built", "proposed"})
    for (const auto& col : profiles.value(key, json::array()))
      for (const auto& v : col) top = std::max(top, std::abs(v.get<double>()));
  auto path = [&](const json& col, const char* colour, const char* dash) {
    s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" "
      << "stroke-dasharray=\"" << dash << "\" points=\"";
    const std::size_t n = col.size();
    for (std::size_t j = 0; j < n; ++j)
      s << pad + (w - 2 * pad) * static_cast<double>(j) / static_cast<double>(n - 1) << ","
        << h - pad - (h - 2 * pad) * col[j].get<double>() / top << " ";
    s << "\"/>";
  };
  for (const auto& col : profiles.value("built", json::array())) path(col, "#888", "6,4");
  for (const auto& col : profiles.value("proposed", json::array())) path(col, "#1565c0", "none");
  s << "<line x1=\"" << pad << "\" y1=\"" << h - pad << "\" x2=\"" << w - pad << "\" y2=\""
    << h - pad << "\" stroke=\"black\"/><text x=\"" << pad << "\" y=\"" << h - 8
    << "\" font-size=\"12\">tail</text><text x=\"" << w - pad - 28 << "\" y=\"" << h - 8
    << "\" font-size=\"12\">head</text></svg>";
  return s.str();
}

std::string section(const json& d) {
  std::ostringstream h;
  const json& body = d.value("body_model", json::object());
  h << "<h2>For the next build</h2>\n<p>Proposed by <code>swimbench design</code> from this "
       "experiment's identification: "
    << d.value("actuators", 0) << " actuators, footprints (tail 0, head 1) ";
  for (const auto& f : d.value("footprints", json::array()))
    h << "[" << number(f.at(0), "%.3f") << ", " << number(f.at(1), "%.3f") << "] ";
  h << "(profile " << escape(d.at("constraints").value("profile", "?")) << ", each at least "
    << number(d.at("constraints").at("footprint_min"), "%.2f") << " L long). Its body model: an "
    << "elastic beam in water, sperm number " << number(body.at("sperm_number"), "%.2f")
    << " at the gait frequency, "
    << number(json(100.0 * body.value("relative_residual", std::nan(""))), "%.0f")
    << " % of the identified response unexplained.</p>\n<table>\n";
  auto row = [&](const std::string& k, const std::string& v) {
    h << "<tr><td class=\"l\">" << k << "</td><td>" << v << "</td></tr>\n";
  };
  const std::string objective = escape(d.value("objective", "?"));
  row("proposed robot, predicted efficiency (" + objective + ")",
      number(d.at("predicted").at("efficiency")) + " &plusmn; " +
          number(d.at("predicted_efficiency_spread"), "%.2g") + " (jackknife over " +
          std::to_string(d.value("jackknife_fits", 0)) + " fits)");
  row("built robot, predicted on the same body model",
      number(d.at("built_robot_on_the_body_model").at("efficiency")));
  row("built robot's best trial: predicted, measured",
      number(d.at("built_robot_best_trial_predicted")) + ", " +
          number(d.at("built_robot_measured_best")));
  h << "</table>\n<figure>" << profiles_svg(d.value("profiles", json::object()))
    << "<figcaption>Preferred curvature per unit setpoint along the body: the built robot's "
       "actuators dashed, the proposal's solid.</figcaption></figure>\n<p>Check it as the lab "
       "would: <code>swimbench run next-build/experiment.yaml --out DIR</code> runs the "
       "proposed robot's closed loop.</p>\n";
  return h.str();
}

}  // namespace

std::string next_build_section(const fs::path& dir) {
  const fs::path file = dir / "next-build" / "design.json";
  if (!fs::exists(file)) return {};
  std::ifstream in(file);
  const json d = json::parse(in, nullptr, false);
  if (!d.is_object() || !d.contains("predicted") || !d.contains("constraints") ||
      !d.contains("body_model"))
    return "<h2>For the next build</h2>\n<p>" + escape(file.string()) +
           " does not read as a design (swimbench design writes it).</p>\n";
  try {
    return section(d);
  } catch (const json::exception& e) {
    return "<h2>For the next build</h2>\n<p>" + escape(file.string()) + ": " + escape(e.what()) +
           "</p>\n";
  }
}

}  // namespace swimbench::bench
