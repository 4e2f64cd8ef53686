// `swimbench report DIR [--out TO] [--screenshot FILE]`: one self-contained HTML page for an
// experiment (figures embedded as PNG data, also written to DIR/figures/ or TO/figures/), read
// from the trial store and the summary alone, so it can be made again at any time, also of a
// stopped or read-only experiment.
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../figures/experiment_figures.hpp"
#include "../figures/figure_html.hpp"
#include "../figures/interactive_charts.hpp"
#include "../figures/next_build_section.hpp"
#include "child_process.hpp"
#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"
#include "swimbench/bench/plant/plant_config.hpp"
#include "swimbench/bench/trial/objective.hpp"
#include "swimbench/bench/trial/trial_details.hpp"
#include "swimbench/bench/trial/trial_store.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {
namespace {

// Runs a program found on PATH with its output discarded; its exit status, or -1 if it could not
// start or did not exit normally.
int run_quietly(const std::vector<std::string>& args) {
  try {
    return wait_child(start_child(args, "/dev/null"));
  } catch (const std::runtime_error&) {
    return -1;
  }
}

// A file: URL for an absolute path, with the bytes a URL cannot carry as they are escaped.
std::string file_url(const std::filesystem::path& p) {
  static const char* hex = "0123456789ABCDEF";
  std::string url = "file://";
  for (const unsigned char c : p.string()) {
    if (std::isalnum(c) || std::strchr("/-._~", c) != nullptr) {
      url += static_cast<char>(c);
    } else {
      url += '%';
      url += hex[c >> 4];
      url += hex[c & 15];
    }
  }
  return url;
}

namespace fs = std::filesystem;
namespace opt = swimbench::optimizer;
using nlohmann::json;

std::string num(double v, const char* f = "%.4f") {
  if (!std::isfinite(v)) return "&ndash;";
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// What the host asked the body to do: the command's curvature field at the measured grid.
Eigen::MatrixXd commanded_field(const opt::GaitFile& command, int bins, int points) {
  const opt::Gait g = command.make_gait();
  Eigen::MatrixXd f(bins, points);
  for (int k = 0; k < bins; ++k) {
    const Eigen::VectorXd b = g.shape((k + 0.5) / bins);
    for (int j = 0; j < points; ++j) {
      double v = 0.0;
      for (std::size_t i = 0; i < command.modes.size(); ++i)
        v += command.modes[i].curvature(static_cast<double>(j) / (points - 1)) *
             b(static_cast<Eigen::Index>(i));
      f(k, j) = v;
    }
  }
  return f;
}

struct TrialView {
  const StoredTrial* trial = nullptr;
  json details;
};

Eigen::MatrixXd field_of(const json& d) {
  return d.contains("field") ? matrix_from_json(d["field"]) : Eigen::MatrixXd();
}

// The sample standard deviation of the per-cycle efficiencies, with their count.
std::string spread(const json& d) {
  if (!d.contains("cycles") || !d["cycles"].contains("efficiency")) return "&ndash;";
  std::vector<double> v;
  for (const auto& e : d["cycles"]["efficiency"])
    if (e.is_number()) v.push_back(e.get<double>());
  if (v.size() < 2) return "&ndash;";
  double mean = 0.0, ss = 0.0;
  for (double e : v) mean += e / static_cast<double>(v.size());
  for (double e : v) ss += (e - mean) * (e - mean);
  return "&plusmn;" + num(std::sqrt(ss / static_cast<double>(v.size() - 1))) + " (" +
         std::to_string(v.size()) + ")";
}

// What the report shows, read from the experiment directory alone.
struct ReportData {
  std::vector<StoredTrial> trials;
  std::vector<TrialView> views;  // one per trial, pointing into `trials`
  json summary = json::object();
  std::string version, config;
  const TrialView* open_loop = nullptr;
  const TrialView* best = nullptr;
  const TrialView* grade = nullptr;
  double plant_optimum = std::nan("");
  double sign = 1.0;
};

// The trials and summary of DIR into `d` (which must not move after: its views point into it),
// and the open-loop, best and grading trials as the summary picks them; an error line otherwise.
std::string read_report_data(const fs::path& dir, ReportData& d) {
  const fs::path store_path = dir / "trials.sqlite";
  if (!TrialStore::exists(store_path.string()))  // an empty file too: a probe's, not a store
    return dir.string() + ": no trial store (trials.sqlite)";
  const TrialStore store = TrialStore::read_only(store_path.string());
  d.trials = store.trials();
  if (d.trials.empty()) return dir.string() + ": the experiment has no trial yet";
  d.version = store.meta("version").value_or("?");
  d.config = store.meta("config").value_or("?");
  if (fs::exists(dir / "summary.json"))
    d.summary = json::parse(read_all(dir / "summary.json"), nullptr, false);
  if (!d.summary.is_object()) d.summary = json::object();  // unreadable or not a summary
  d.views.reserve(d.trials.size());
  for (const auto& t : d.trials) {
    TrialView v{&t, json::parse(t.details, nullptr, false)};
    if (v.details.is_discarded()) v.details = json::object();
    d.views.push_back(std::move(v));
  }
  // The best as the experiment's summary picks it: on the floored efficiency.
  const double floor = d.summary.value("min_displacement", json(0.0)).is_number()
                           ? d.summary["min_displacement"].get<double>()
                           : 0.0;
  BestTrial ranking;
  for (const auto& v : d.views) {
    const StoredTrial& t = *v.trial;
    if (!t.valid) continue;
    if (t.kind == TrialKind::kPlantOptimum) {
      d.grade = &v;
      d.plant_optimum = t.efficiency;
      continue;
    }
    if (t.kind == TrialKind::kOpenLoop) d.open_loop = &v;
    if (ranking.offer(t.efficiency, floored_efficiency(t.efficiency, t.displacement, floor)))
      d.best = &v;
  }
  d.sign = ranking.sign();
  return {};
}

using Figures = std::vector<std::pair<std::string, std::string>>;  // file, caption

// The commanded and measured curvature fields of the open-loop and best trials, when known.
void add_field_figure(const ReportData& d, const fs::path& to, Figures& figures) {
  std::vector<FieldPanel> panels;
  auto add_fields = [&](const TrialView* v, const std::string& name) {
    if (!v || !v->details.contains("command")) return;
    const Eigen::MatrixXd measured = field_of(v->details);
    const int bins = measured.size() ? static_cast<int>(measured.rows()) : 20;
    const int points = measured.size() ? static_cast<int>(measured.cols()) : 20;
    const opt::GaitFile command = opt::parse_gait_json(v->details["command"], "trial command");
    panels.push_back({name + ": commanded", commanded_field(command, bins, points)});
    panels.push_back({name + ": measured", measured});
  };
  auto number = [](const TrialView* v) { return std::to_string(v ? v->trial->index + 1 : 0); };
  add_fields(d.open_loop, "open loop (trial " + number(d.open_loop) + ")");
  add_fields(d.best, "best (trial " + number(d.best) + ")");
  if (panels.empty()) return;
  field_panels((to / "figures/curvature_fields.png").string(), panels);
  figures.push_back({"curvature_fields.png",
                     "Curvature fields over one cycle (s from tail, bottom, to head, top): "
                     "what the host commanded and the camera's phase-averaged measurement."});
}

// The tracked trajectories of the open-loop, best and grading trials in the tank.
void add_trajectory_figure(const ReportData& d, const fs::path& dir, const fs::path& to,
                           Figures& figures) {
  Tank tank;
  if (fs::exists(dir / "plant.yaml")) {
    try {
      tank = read_plant_config((dir / "plant.yaml").string()).plant.tank;
    } catch (const ConfigError&) {
    }
  }
  std::vector<TrajectoryTrace> traces;
  auto add_trace = [&](const TrialView* v, const std::string& label) {
    if (!v || !v->details.contains("trajectory")) return;
    TrajectoryTrace tr{label, {}};
    for (const auto& p : v->details["trajectory"])
      if (p.is_array() && p.size() == 3)
        tr.points.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
    traces.push_back(std::move(tr));
  };
  add_trace(d.open_loop, "open loop");
  add_trace(d.best, "best");
  add_trace(d.grade, "plant optimum");
  trajectories((to / "figures/trajectory.png").string(), tank, traces);
  figures.push_back(
      {"trajectory.png", "The swimmer's tracked trajectory over the measured cycles."});
}

Figures render_figures(const ReportData& d, const fs::path& dir, const fs::path& to) {
  Figures figures;
  learning_curve((to / "figures/learning_curve.png").string(), d.trials, d.sign, d.plant_optimum);
  figures.push_back({"learning_curve.png",
                     "Learning curve: the best measured efficiency so far against the trial."});
  measured_against_predicted((to / "figures/measured_vs_predicted.png").string(), d.trials);
  figures.push_back({"measured_vs_predicted.png",
                     "Measured efficiency against what the host's model predicted for the same "
                     "command (its believed actuator shapes, unit gains, no lag, its fluid)."});
  add_field_figure(d, to, figures);
  add_trajectory_figure(d, dir, to, figures);
  return figures;
}

void summary_table(const json& summary, std::ostream& h) {
  auto srow = [&](const std::string& k, const std::string& v) {
    h << "<tr><td class=\"l\">" << k << "</td><td>" << v << "</td></tr>\n";
  };
  auto sval = [&](const char* key, const char* f = "%.4f") {
    return summary.contains(key) && summary[key].is_number() ? num(summary[key].get<double>(), f)
                                                             : std::string("&ndash;");
  };
  h << "<table>\n";
  srow("trials (valid)", sval("trials", "%.0f") + " (" + sval("valid_trials", "%.0f") + ")");
  srow("open-loop model optimum, measured", sval("open_loop_efficiency"));
  srow("best measured", sval("best_efficiency") + " (trial " + sval("best_trial", "%.0f") + ")");
  srow("plant's own optimum, measured", sval("plant_optimum_efficiency"));
  srow("best / open loop", sval("improvement_over_open_loop", "%.3f"));
  srow("best / plant optimum", sval("fraction_of_plant_optimum", "%.3f"));
  srow("trials to 1.15 &times; open loop and 95 % of the plant optimum",
       summary.contains("trials_to_target") && summary["trials_to_target"].is_number() &&
               summary["trials_to_target"].get<int>() > 0
           ? std::to_string(summary["trials_to_target"].get<int>())
           : "not reached");
  if (summary.value("stopped", false))
    srow("stopped", escape(summary.value("stop_reason", "")) + " (--resume continues)");
  h << "</table>\n";
}

void trial_table(const std::vector<TrialView>& views, std::ostream& h) {
  h << "<h2>Trials</h2>\n<table><tr><th>trial</th><th>kind</th><th>valid</th><th>reason</th>"
    << "<th>displacement (L/cycle)</th><th>truth (L/cycle)</th><th>cost</th>"
    << "<th>efficiency</th><th>spread over cycles</th><th>predicted</th><th>seconds</th></tr>\n";
  for (const auto& v : views) {
    const StoredTrial& t = *v.trial;
    h << "<tr" << (t.valid ? "" : " class=\"invalid\"") << "><td>" << t.index + 1
      << "</td><td class=\"l\">" << escape(describe(t.kind)) << "</td><td>"
      << (t.valid ? "yes" : "no") << "</td><td class=\"l\">" << escape(t.reason) << "</td><td>"
      << num(t.displacement) << "</td><td>" << num(t.truth_displacement) << "</td><td>"
      << num(t.cost) << "</td><td>" << num(t.efficiency) << "</td><td>" << spread(v.details)
      << "</td><td>" << num(t.predicted_efficiency) << "</td><td>"
      << num(t.finished_s - t.started_s, "%.1f") << "</td></tr>\n";
  }
  h << "</table>\n";
}

// The page: summary, the figures as interactive charts (the PNG beside each, folded), the trial
// table.
std::string render_html(const ReportData& d, const Figures& figures, const fs::path& dir,
                        const fs::path& to) {
  std::ostringstream h;
  h << page_head("swimbench experiment " + dir.filename().string());
  h << "<h1>swimbench experiment: " << escape(fs::absolute(dir).filename().string()) << "</h1>\n";
  h << "<p>swimbench " << escape(d.version) << "; configuration " << escape(d.config)
    << "</p>\n<h2>Summary</h2>\n";
  summary_table(d.summary, h);
  for (const auto& [file, caption] : figures)
    h << figure_html(to / "figures", file, caption, "figures/");
  h << next_build_section(dir);
  trial_table(d.views, h);
  h << "<p>Efficiency: displacement per cycle (tracked, body lengths, forward) over the "
       "cost of the measured curvature field with the model's reduced metric. Truth: the "
       "simulated plant's own displacement over the same cycles (simulation only).</p>\n"
       "</body></html>\n";
  return h.str();
}

// Debian's Chromium, headless: what an operator's browser shows, without a display. Its
// arguments go as a vector, never through a shell, so any path works.
bool take_screenshot(const fs::path& page, const std::string& screenshot) {
  const std::vector<std::string> cmd = {
      "chromium", "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
      // time for the charts to draw before the shot
      "--virtual-time-budget=10000", "--window-size=1200,3400",
      "--screenshot=" + fs::absolute(screenshot).string(), file_url(fs::absolute(page))};
  if (run_quietly(cmd) == 0 && fs::exists(screenshot)) return true;
  std::cerr << "swimbench report: the headless browser could not take the screenshot "
               "(is chromium installed?)\n";
  return false;
}

int make_report(const fs::path& dir, const fs::path& to, const std::string& screenshot,
                std::ostream& out) {
  ReportData d;
  if (const std::string error = read_report_data(dir, d); !error.empty()) {
    std::cerr << "swimbench report: " << error << "\n";
    return 2;
  }
  std::error_code ec;
  fs::create_directories(to / "figures", ec);
  if (ec || ::access((to / "figures").c_str(), W_OK) != 0) {
    std::cerr << "swimbench report: cannot write into " << to.string()
              << " (read-only?); --out DIR writes the report elsewhere\n";
    return 2;
  }
  const Figures figures = render_figures(d, dir, to);
  const fs::path page = to / "report.html";
  try {
    write_text_file(page, render_html(d, figures, dir, to));
  } catch (const std::exception& e) {
    std::cerr << "swimbench report: " << e.what() << "\n";
    return 1;
  }
  out << "report: " << fs::absolute(page).string() << " (figures in " << (to / "figures").string()
      << ")\n";
  if (screenshot.empty()) return 0;
  if (!take_screenshot(page, screenshot)) return 1;
  out << "screenshot: " << fs::absolute(screenshot).string() << "\n";
  return 0;
}

}  // namespace

int write_experiment_report(const std::string& dir, const std::string& screenshot,
                            std::ostream& out, const std::string& to) {
  try {
    return make_report(dir, to.empty() ? fs::path(dir) : fs::path(to), screenshot, out);
  } catch (const TrialStoreError& e) {
    std::cerr << "swimbench report: " << e.what() << "\n";
    return 2;
  } catch (const opt::GaitFileError& e) {
    std::cerr << "swimbench report: " << e.what() << "\n";
    return 2;
  }
}

void add_report_command(CLI::App& app, int& status) {
  auto dir = std::make_shared<std::string>();
  auto shot = std::make_shared<std::string>();
  auto to = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("report", imaging_description("report"));
  c->add_option("dir", *dir, "experiment directory (swimbench run --out)")->required();
  c->add_option("--screenshot", *shot, "also take a PNG screenshot of it in headless Chromium");
  c->add_option("--out", *to,
                "write report.html and figures/ here instead (for a read-only experiment)");
  c->callback(
      [dir, shot, to, &status] { status = write_experiment_report(*dir, *shot, std::cout, *to); });
}

}  // namespace swimbench::bench
