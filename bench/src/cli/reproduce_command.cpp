// The paper's comparison: every swimmer's optimum at low and high Re, the table normalised by
// the best swimmer, the curvature-field NMSE and third-mode orthogonality, and the figures.
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../figures/figure_html.hpp"
#include "../figures/paper_figures.hpp"
#include "optimize_support.hpp"
#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/imaging_commands.hpp"
#include "swimbench/optimizer/curvature_field.hpp"

namespace swimbench::bench {

using nlohmann::json;
using namespace swimbench::optimizer;
namespace fs = std::filesystem;

namespace {
struct ReproduceArgs {
  std::string out = "reproduce-out", re = "both";
  int segments = 100, max_evaluations = 400;
  bool quick = false;
};

struct Row {
  std::string swimmer, re;
  OptimizationResult result;
  std::string file;
};

// Mode 3's share of the curvature field, and its L2(s) cosine with the plane of modes 1 and 2.
json third_mode_report(const GaitFile& f) {
  const int ns = 200, nt = 100;
  const Gait g = f.make_gait();
  double share_num = 0.0, total = 0.0;
  for (int r = 0; r < nt; ++r) {
    const Eigen::VectorXd b = g.shape(static_cast<double>(r) / nt);
    for (int j = 0; j < ns; ++j) {
      const double s = static_cast<double>(j) / (ns - 1);
      double k = 0.0;
      for (int i = 0; i < 3; ++i) k += f.modes[i].curvature(s) * b(i);
      const double k3 = f.modes[2].curvature(s) * b(2);
      share_num += k3 * k3;
      total += k * k;
    }
  }
  Eigen::MatrixXd basis(ns, 3);
  for (int j = 0; j < ns; ++j)
    for (int i = 0; i < 3; ++i)
      basis(j, i) = f.modes[i].curvature(static_cast<double>(j) / (ns - 1));
  const Eigen::MatrixXd plane = basis.leftCols(2);
  const Eigen::VectorXd k3 = basis.col(2);
  const Eigen::VectorXd proj = plane * plane.colPivHouseholderQr().solve(k3);
  return {{"curvature_share", share_num / total},
          {"cosine_with_modes_1_2", proj.norm() / k3.norm()}};
}

const GaitFile* find_row(const std::vector<Row>& rows, const std::string& re,
                         const std::string& swimmer) {
  for (const auto& r : rows)
    if (r.re == re && r.swimmer == swimmer) return &r.result.file;
  return nullptr;
}

// The paper's chain at each Re: circles for three-link and serpenoid, then each optimum seeds the
// next. A nonzero status (and the rows so far) when an optimisation fails.
int optimise_chain(const ReproduceArgs& a, const std::vector<std::string>& regimes,
                   std::vector<Row>& rows) {
  for (const auto& re : regimes) {
    const FluidModel fluid{re == "high" ? Regime::High : Regime::Low, 2.0, 100.0};
    std::map<std::string, GaitFile> best;
    const std::vector<std::pair<std::string, std::string>> plan = {{"three-link", ""},
                                                                   {"serpenoid", ""},
                                                                   {"modes:2", "serpenoid"},
                                                                   {"modes:3", "modes:2"},
                                                                   {"flexible", "modes:2"}};
    for (const auto& [swimmer, seed] : plan) {
      OptimizeRequest req;
      req.swimmer = swimmer;
      req.fluid = fluid;
      if (!seed.empty()) req.seed = best.at(seed);
      req.options.segments = a.segments;
      req.options.max_evaluations = a.max_evaluations;
      // The paper has no high-Re flexible swimmer. Run to convergence it takes about 160
      // iterations (half a minute here) for little: its cost counts the force along all ten
      // unit modes, where a two-mode robot's structure carries the other eight for free. A
      // small budget keeps it in the table without doubling the run.
      if (re == "high" && swimmer == "flexible")
        req.options.max_evaluations = std::min(a.max_evaluations, 12);
      std::string name = re + "_" + swimmer;
      for (auto& c : name)
        if (c == ':') c = '_';
      req.out = (fs::path(a.out) / (name + ".json")).string();
      std::fprintf(stderr, "%-5s Re %-10s ... ", re.c_str(), swimmer.c_str());
      std::ostringstream sink;
      OptimizationResult r;
      if (const int rc = run_optimize(req, sink, std::cerr, &r); rc != 0) return rc;
      std::fprintf(stderr, "efficiency %.5f in %.1f s (%d evaluations)\n", r.evaluation.efficiency,
                   r.seconds, r.evaluations);
      best[swimmer] = r.file;
      rows.push_back({swimmer, re, r, req.out});
    }
  }
  return 0;
}

// The table, normalised by the best swimmer at each Re: printed, as JSON, and as bar panels.
json efficiency_table(const std::vector<Row>& rows, const std::vector<std::string>& regimes,
                      std::vector<std::vector<Bar>>& panels, std::vector<std::string>& titles) {
  json table = json::array();
  std::map<std::string, double> top;
  for (const auto& r : rows) top[r.re] = std::max(top[r.re], r.result.evaluation.efficiency);
  std::printf("\n%-6s %-11s %11s %11s %9s %9s  %s\n", "Re", "swimmer", "efficiency", "normalised",
              "seconds", "evals", "termination");
  for (const auto& re : regimes) {
    panels.emplace_back();
    titles.push_back(re + " Re: optimal efficiency");
    for (const auto& r : rows) {
      if (r.re != re) continue;
      const double eta = r.result.evaluation.efficiency, norm = eta / top[re];
      std::printf("%-6s %-11s %11.5f %11.4f %9.1f %9d  %s\n", re.c_str(), r.swimmer.c_str(), eta,
                  norm, r.result.seconds, r.result.evaluations, r.result.termination.c_str());
      table.push_back({{"re", re},
                       {"swimmer", r.swimmer},
                       {"efficiency", eta},
                       {"normalised", norm},
                       {"seconds", r.result.seconds},
                       {"evaluations", r.result.evaluations},
                       {"iterations", r.result.iterations},
                       {"termination", r.result.termination},
                       {"file", fs::path(r.file).filename().string()}});
      panels.back().push_back({r.swimmer, norm, eta});
    }
  }
  return table;
}

// The paper's two field comparisons: the low-Re two-mode against the flexible field, and the
// high-Re third mode's share and orthogonality.
void field_comparisons(const std::vector<Row>& rows, json& report) {
  if (const GaitFile* two = find_row(rows, "low", "modes:2"),
      *flex = find_row(rows, "low", "flexible");
      two && flex) {
    const double nmse =
        normalised_mse(curvature_field(*two, 100, 100), curvature_field(*flex, 100, 100));
    report["nmse_two_mode_vs_flexible_low_re"] = nmse;
    std::printf(
        "\nlow Re: NMSE between the two-mode and flexible curvature fields: %.2f %% (paper: "
        "about 1.3 %%)\n",
        100 * nmse);
  }
  if (const GaitFile* three = find_row(rows, "high", "modes:3")) {
    report["third_mode_high_re"] = third_mode_report(*three);
    std::printf(
        "high Re: third mode carries %.2f %% of the curvature field; its cosine with the plane "
        "of the first two is %.3f\n",
        100 * report["third_mode_high_re"]["curvature_share"].get<double>(),
        report["third_mode_high_re"]["cosine_with_modes_1_2"].get<double>());
  }
}

void draw_figures(const ReproduceArgs& a, const std::vector<Row>& rows,
                  const std::vector<std::string>& regimes,
                  const std::vector<std::vector<Bar>>& panels,
                  const std::vector<std::string>& titles) {
  const fs::path dir(a.out);
  efficiency_bars((dir / "fig5_efficiency.png").string(), titles, panels);
  for (const auto& re : regimes) {
    std::vector<GaitFile> files;
    std::vector<std::string> names;
    for (const auto& r : rows)
      if (r.re == re) files.push_back(r.result.file), names.push_back(r.swimmer);
    swimmer_snapshots((dir / ("fig7_snapshots_" + re + ".png")).string(), names, files, a.segments);
  }
  if (const GaitFile* two = find_row(rows, "low", "modes:2"),
      *flex = find_row(rows, "low", "flexible");
      two && flex)
    curvature_fields((dir / "fig6_curvature_low.png").string(),
                     {"low Re two-mode", "low Re flexible"}, {*two, *flex});
  if (const GaitFile* two = find_row(rows, "high", "modes:2"),
      *three = find_row(rows, "high", "modes:3");
      two && three)
    curvature_fields((dir / "fig6_curvature_high.png").string(),
                     {"high Re two-mode", "high Re three-mode"}, {*two, *three});
  const std::string re3 = regimes.back();
  if (const GaitFile* two = find_row(rows, re3, "modes:2"))
    connection_field_map((dir / "fig3_connection.png").string(), re3 + " Re two-mode optimum", *two,
                         a.segments);
}

// reproduce.html beside the figures: the table and every figure as an interactive chart.
void write_page(const fs::path& dir, const json& report) {
  std::ostringstream h;
  h << page_head("swimbench reproduce") << "<h1>The paper's comparison</h1>\n<table><tr>"
    << "<th>Re</th><th>swimmer</th><th>efficiency</th><th>of the best</th><th>seconds</th>"
    << "<th>file</th></tr>\n";
  for (const auto& r : report["table"]) {
    char cells[128];
    std::snprintf(cells, sizeof cells, "<td>%.5f</td><td>%.4f</td><td>%.1f</td>",
                  r["efficiency"].get<double>(), r["normalised"].get<double>(),
                  r["seconds"].get<double>());
    h << "<tr><td class=\"l\">" << escape(r["re"].get<std::string>()) << "</td><td class=\"l\">"
      << escape(r["swimmer"].get<std::string>()) << "</td>" << cells << "<td class=\"l\">"
      << escape(r["file"].get<std::string>()) << "</td></tr>\n";
  }
  h << "</table>\n";
  const std::pair<const char*, const char*> figures[] = {
      {"fig5_efficiency.png", "Each swimmer's optimal efficiency (paper, Fig. 5)."},
      {"fig6_curvature_low.png", "Curvature fields of the low-Re optima (Fig. 6)."},
      {"fig6_curvature_high.png", "Curvature fields of the high-Re optima (Fig. 6)."},
      {"fig7_snapshots_low.png", "The low-Re optima over one period (Fig. 7)."},
      {"fig7_snapshots_high.png", "The high-Re optima over one period (Fig. 7)."},
      {"fig3_connection.png", "The two-mode optimum's local connection over (s, t) (Fig. 3)."}};
  for (const auto& [png, caption] : figures)
    if (fs::exists(dir / png)) h << figure_html(dir, png, caption, "");
  h << "</body></html>\n";
  write_text_file(dir / "reproduce.html", h.str());
}

int reproduce(ReproduceArgs a) {
  if (a.quick) {
    a.segments = 40;
    a.max_evaluations = 60;
  }
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || ::access(a.out.c_str(), W_OK) != 0) {
    std::cerr << "swimbench reproduce: " << a.out << ": cannot create or write the folder\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> regimes;
  if (a.re != "high") regimes.push_back("low");
  if (a.re != "low") regimes.push_back("high");
  std::vector<Row> rows;
  if (const int rc = optimise_chain(a, regimes, rows); rc != 0) return rc;
  std::vector<std::vector<Bar>> panels;
  std::vector<std::string> titles;
  json report = {{"table", efficiency_table(rows, regimes, panels, titles)},
                 {"segments", a.segments},
                 {"max_evaluations", a.max_evaluations},
                 {"gradient", rows.empty() ? "" : rows.front().result.gradient}};
  field_comparisons(rows, report);
  try {
    draw_figures(a, rows, regimes, panels, titles);
  } catch (const std::exception& e) {
    std::cerr << "swimbench reproduce: " << e.what() << "\n";
    return 1;
  }
  report["total_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_json_file(fs::path(a.out) / "reproduce.json", report);
  try {
    write_page(a.out, report);
  } catch (const std::exception& e) {
    std::cerr << "swimbench reproduce: " << e.what() << "\n";
    return 1;
  }
  std::printf("total %.1f s; table, gait files and figures in %s\n",
              report["total_seconds"].get<double>(), a.out.c_str());
  return 0;
}

}  // namespace

void add_reproduce_command(CLI::App& app, int& status) {
  auto a = std::make_shared<ReproduceArgs>();
  auto* cmd = app.add_subcommand("reproduce", imaging_description("reproduce"));
  cmd->add_option("--out", a->out, "output folder (table, gait files, figures)");
  cmd->add_option("--re", a->re, "low, high or both")
      ->check(CLI::IsMember({"low", "high", "both"}));
  cmd->add_option("--segments", a->segments, "body segments N")->check(CLI::Range(10, 10000));
  cmd->add_option("--max-evaluations", a->max_evaluations, "per optimisation")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--quick", a->quick,
                "coarse: 40 segments, 60 evaluations per optimisation (a smoke run)");
  cmd->callback([a, &status] { status = reproduce(*a); });
}

}  // namespace swimbench::bench
