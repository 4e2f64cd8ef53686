#include "interactive_charts.hpp"

#include <cmath>
#include <utility>

namespace swimbench::bench {

namespace assets {
std::string vega_js();
std::string vega_lite_js();
std::string vega_embed_js();
}  // namespace assets

using nlohmann::json;

namespace {
const json kQ = "quantitative", kN = "nominal";

// Pan and zoom on both axes, and a legend whose entries show one series (shift-click: more).
json interactive(json spec, const std::string& series) {
  spec["params"] = json::array({{{"name", "zoom"}, {"select", "interval"}, {"bind", "scales"}},
                                {{"name", "pick"},
                                 {"select", {{"type", "point"}, {"fields", {series}}}},
                                 {"bind", "legend"}}});
  spec["encoding"]["opacity"] = {{"condition", {{"param", "pick"}, {"value", 1}}}, {"value", 0.15}};
  return spec;
}

json learning_curve(const json& d) {
  json points = json::array(), best = json::array();
  for (const auto& t : d["trials"]) {
    const bool valid = t["valid"].get<bool>();
    points.push_back({{"trial", t["trial"]},
                      {"kind", valid ? t["kind"] : json("invalid")},
                      {"efficiency", valid ? t["efficiency_along_travel"] : json(0.0)}});
    if (!t["best_so_far"].is_null())
      best.push_back({{"trial", t["trial"]}, {"best so far", t["best_so_far"]}});
  }
  json layers = json::array();
  layers.push_back(interactive(
      {{"data", {{"values", points}}},
       {"mark", {{"type", "point"}, {"filled", true}, {"size", 70}, {"tooltip", true}}},
       {"encoding",
        {{"x", {{"field", "trial"}, {"type", kQ}}},
         {"y", {{"field", "efficiency"}, {"type", kQ}, {"title", "measured efficiency"}}},
         {"color", {{"field", "kind"}, {"type", kN}}},
         {"shape", {{"field", "kind"}, {"type", kN}}}}}},
      "kind"));
  layers.push_back(
      {{"data", {{"values", best}}},
       {"mark", {{"type", "line"}, {"interpolate", "step-after"}, {"color", "#222"}}},
       {"encoding",
        {{"x", {{"field", "trial"}, {"type", kQ}}},
         {"y", {{"field", "best so far"}, {"type", kQ}, {"title", "measured efficiency"}}}}}});
  for (const char* level : {"open_loop", "plant_optimum"})
    if (d[level].is_number())
      layers.push_back(
          {{"data", {{"values", json::array({{{"level", level}, {"y", d[level]}}})}}},
           {"mark", {{"type", "rule"}, {"strokeDash", {6, 4}}, {"tooltip", true}}},
           {"encoding",
            {{"y", {{"field", "y"}, {"type", kQ}}},
             {"color", {{"value", std::string(level) == "open_loop" ? "#1f5fb4" : "#b44"}}}}}});
  return {{"title", "Learning curve: every trial, the best so far, open loop and plant optimum"},
          {"width", 700},
          {"height", 320},
          {"layer", layers}};
}

json measured_vs_predicted(const json& d) {
  double lo = 0.0, hi = 0.0;
  for (const auto& p : d["points"])
    for (const char* k : {"predicted", "measured"})
      if (p[k].is_number()) {
        lo = std::min(lo, p[k].get<double>());
        hi = std::max(hi, p[k].get<double>());
      }
  json layers = json::array();
  layers.push_back(interactive(
      {{"data", {{"values", d["points"]}}},
       {"mark", {{"type", "point"}, {"filled", true}, {"size", 70}, {"tooltip", true}}},
       {"encoding",
        {{"x", {{"field", "predicted"}, {"type", kQ}, {"title", "predicted by the model"}}},
         {"y", {{"field", "measured"}, {"type", kQ}, {"title", "measured"}}},
         {"color", {{"field", "kind"}, {"type", kN}}}}}},
      "kind"));
  layers.push_back({{"data", {{"values", json::array({{{"v", lo}}, {{"v", hi}}})}}},
                    {"mark", {{"type", "line"}, {"strokeDash", {6, 4}}, {"color", "#222"}}},
                    {"encoding",
                     {{"x", {{"field", "v"}, {"type", kQ}, {"title", "predicted by the model"}}},
                      {"y", {{"field", "v"}, {"type", kQ}, {"title", "measured"}}}}}});
  return {{"title", "Measured against predicted efficiency (dashed: equal)"},
          {"width", 420},
          {"height", 420},
          {"layer", layers}};
}

// Heat maps side by side, one colour scale (red > 0, blue < 0), rows of `matrix_key` over the
// y axis and its columns over x, both scaled to [0, 1].
json heat_maps(const std::string& title, const json& panels, const char* matrix_key,
               const char* x_title, const char* y_title, int width) {
  json cells = json::array();
  for (const auto& panel : panels) {
    const auto& field = panel[matrix_key];
    const std::size_t rows = field.size();
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t cols = field[r].size();
      for (std::size_t c = 0; c < cols; ++c)
        cells.push_back(
            {{"panel", panel["title"]},
             {"row", static_cast<double>(r) / static_cast<double>(rows)},
             {"column", cols > 1 ? static_cast<double>(c) / static_cast<double>(cols - 1) : 0.0},
             {"value", field[r][c]}});
    }
  }
  const json no_labels = {{"labels", false}, {"ticks", false}};
  return {
      {"title", title},
      {"data", {{"values", cells}}},
      {"facet", {{"field", "panel"}, {"type", kN}, {"title", nullptr}, {"sort", nullptr}}},
      {"columns", 3},
      {"spec",
       {{"width", width},
        {"height", 200},
        {"mark", {{"type", "rect"}, {"tooltip", true}}},
        {"encoding",
         {{"x",
           {{"field", "column"}, {"type", "ordinal"}, {"title", x_title}, {"axis", no_labels}}},
          {"y", {{"field", "row"}, {"type", "ordinal"}, {"title", y_title}, {"axis", no_labels}}},
          {"color",
           {{"field", "value"},
            {"type", kQ},
            {"scale", {{"scheme", "redblue"}, {"reverse", true}, {"domainMid", 0}}}}}}}}}};
}

json curvature_fields(const json& d) {
  // Phase across, s up (tail at the bottom), as the still image.
  json panels = json::array();
  for (const auto& p : d["panels"]) {
    json transposed = json::array();
    const auto& f = p["curvature"];
    for (std::size_t c = 0; !f.empty() && c < f[0].size(); ++c) {
      json row = json::array();
      for (std::size_t r = 0; r < f.size(); ++r) row.push_back(f[r][c]);
      transposed.insert(transposed.begin(), row);
    }
    panels.push_back({{"title", p["title"]}, {"field", transposed}});
  }
  return heat_maps("Curvature kappa(s, phase), 1/L: commanded and measured", panels, "field",
                   "phase of the cycle", "s (head at the top)", 300);
}

json paper_curvature(const json& d) {
  return heat_maps("Curvature kappa(s, t), 1/L, over one period", d["panels"], "curvature",
                   "s (tail to head)", "t (down)", 260);
}

json connection(const json& d) {
  json panels = json::array();
  for (const auto& [key, title] :
       {std::pair{"connection_x", "A_x(s, t): local connection"},
        std::pair{"forward_speed_made", "A_x dkappa/dt: forward speed made"},
        std::pair{"displacement_gradient", "d(x per cycle)/d kappa(s, t)"}})
    panels.push_back({{"title", title}, {"field", d[key]}});
  json spec = heat_maps(d.value("title", "two-mode optimum") + " (each panel its own colour scale)",
                        panels, "field", "s", "t (down)", 260);
  spec["resolve"] = {{"scale", {{"color", "independent"}}}};
  return spec;
}

json efficiency_bars(const json& d) {
  json bars = json::array();
  for (const auto& panel : d["panels"])
    for (const auto& b : panel["bars"])
      bars.push_back({{"panel", panel["title"]},
                      {"swimmer", b["swimmer"]},
                      {"efficiency", b["efficiency"]},
                      {"of the best", b["of_best"]}});
  return {{"title", "Efficiency of each swimmer's optimum"},
          {"data", {{"values", bars}}},
          {"facet", {{"field", "panel"}, {"type", kN}, {"title", nullptr}}},
          {"spec",
           {{"width", 300},
            {"height", 220},
            {"mark", {{"type", "bar"}, {"tooltip", true}}},
            {"encoding",
             {{"x", {{"field", "swimmer"}, {"type", kN}, {"sort", nullptr}}},
              {"y", {{"field", "efficiency"}, {"type", kQ}}},
              {"color", {{"field", "swimmer"}, {"type", kN}, {"legend", nullptr}}}}}}},
          {"resolve", {{"scale", {{"y", "independent"}}}}}};
}

json snapshots(const json& d) {
  json points = json::array();
  for (const auto& sw : d["swimmers"])
    for (const auto& snap : sw["snapshots"]) {
      int node = 0;
      for (const auto& p : snap["body"])
        points.push_back({{"swimmer", sw["title"]},
                          {"t", snap["t"]},
                          {"node", node++},
                          {"x", p[0]},
                          {"y", p[1]}});
    }
  return {
      {"title", "The optimal swimmers over one period (reported frame, L)"},
      {"data", {{"values", points}}},
      {"facet",
       {{"row", {{"field", "swimmer"}, {"type", kN}, {"title", nullptr}, {"sort", nullptr}}},
        {"column", {{"field", "t"}, {"type", "ordinal"}, {"title", "t / T"}}}}},
      {"spec",
       {{"width", 90},
        {"height", 90},
        {"mark", {{"type", "line"}, {"tooltip", true}}},
        {"encoding",
         {{"x",
           {{"field", "x"}, {"type", kQ}, {"scale", {{"domain", {-0.6, 0.6}}}}, {"axis", nullptr}}},
          {"y",
           {{"field", "y"}, {"type", kQ}, {"scale", {{"domain", {-0.6, 0.6}}}}, {"axis", nullptr}}},
          {"order", {{"field", "node"}, {"type", kQ}}}}}}}};
}

json trajectory(const json& d) {
  json points = json::array();
  for (const auto& tr : d["traces"])
    for (std::size_t i = 0; i < tr["t_s"].size(); ++i)
      points.push_back({{"trial", tr["label"]},
                        {"t (s)", tr["t_s"][i]},
                        {"x (m)", tr["x_m"][i]},
                        {"y (m)", tr["y_m"][i]}});
  return interactive({{"title", "Tracked centre over the measured cycles, tank seen from above"},
                      {"width", 600},
                      {"height", 360},
                      {"data", {{"values", points}}},
                      {"mark", {{"type", "line"}, {"point", {{"size", 12}}}, {"tooltip", true}}},
                      {"encoding",
                       {{"x", {{"field", "x (m)"}, {"type", kQ}, {"scale", {{"zero", false}}}}},
                        {"y", {{"field", "y (m)"}, {"type", kQ}, {"scale", {{"zero", false}}}}},
                        {"order", {{"field", "t (s)"}, {"type", kQ}}},
                        {"color", {{"field", "trial"}, {"type", kN}}}}}},
                     "trial");
}
}  // namespace

std::string chart_library_scripts() {
  std::string out;
  for (const std::string& js : {assets::vega_js(), assets::vega_lite_js(), assets::vega_embed_js()})
    out += "<script>" + js + "</script>\n";
  return out;
}

json chart_spec(const json& d) {
  const std::string figure = d.value("figure", "");
  json spec;
  if (figure == "learning_curve") spec = learning_curve(d);
  if (figure == "measured_vs_predicted") spec = measured_vs_predicted(d);
  if (figure == "curvature_fields") spec = curvature_fields(d);
  if (figure == "trajectory") spec = trajectory(d);
  if (figure == "fig5_efficiency") spec = efficiency_bars(d);
  if (figure.rfind("fig6_curvature", 0) == 0) spec = paper_curvature(d);
  if (figure.rfind("fig7_snapshots", 0) == 0) spec = snapshots(d);
  if (figure == "fig3_connection") spec = connection(d);
  if (!spec.is_null()) spec["$schema"] = "https://vega.github.io/schema/vega-lite/v6.json";
  return spec;
}

std::string chart_element(const std::string& id, const json& spec) {
  // "</" never appears inside the script: a title or label cannot end the element early.
  std::string text = spec.dump();
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 2))
    text.replace(at, 2, "<\\/");
  return "<div class=\"chart\" id=\"" + id + "\"></div>\n<script>vegaEmbed('#" + id + "', " + text +
         ", {actions: false, renderer: 'svg'}).catch(function (e) {\n  document.getElementById('" +
         id + "').textContent = 'this chart failed to draw: ' + e;\n  console.error('chart " + id +
         " failed: ' + e);\n});</script>\n";
}

}  // namespace swimbench::bench
