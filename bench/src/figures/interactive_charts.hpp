#pragma once
// The experiment report's figures as interactive charts (Vega-Lite, drawn by the vendored Vega
// in the page itself: hover for values, drag to pan, wheel to zoom, click a legend entry to show
// only that series). Each chart is built from the figure's own data file (figures/*.json), so
// the chart, the PNG and the exported numbers show the same thing.
#include <nlohmann/json.hpp>
#include <string>

namespace swimbench::bench {

// The <script> elements carrying Vega, Vega-Lite and vega-embed inline (bench/assets/vega).
std::string chart_library_scripts();

// The Vega-Lite specification for a figure's data (its `figure` names which), or null for a
// figure without one.
nlohmann::json chart_spec(const nlohmann::json& figure_data);

// A <div> and the <script> that draws `spec` into it; a chart that fails to draw says so in the
// page and on the browser's console.
std::string chart_element(const std::string& id, const nlohmann::json& spec);

}  // namespace swimbench::bench
