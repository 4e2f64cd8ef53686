// The swimbench binary as users and lab scripts call it: exit status, JSON contract, errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "run_cli.hpp"

namespace {
namespace fs = std::filesystem;
using swimbench::test::run;

const std::string kExamples = SWIMBENCH_EXAMPLES_DIR;

TEST(Cli, EvaluateJsonFollowsTheContract) {
  const auto r = run("evaluate " + kExamples + "/serpenoid_low_re_a6.5.json --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"displacement", "lie_bracket_estimate"})
    for (const char* c : {"x", "y", "theta"}) EXPECT_TRUE(j[key][c].is_number()) << key << "." << c;
  EXPECT_EQ(j["re"], "low");
  EXPECT_EQ(j["segments"], 100);
  // conventions.md anchor (N >= 1000) within 0.5 % already at the default N = 100.
  EXPECT_NEAR(j["efficiency"].get<double>(), 0.253, 0.005 * 0.253);
  EXPECT_NEAR(j["efficiency"].get<double>(),
              std::abs(j["displacement"]["x"].get<double>()) / j["cost"].get<double>(), 1e-12);
}

TEST(Cli, EvaluateDirectionAndSegmentsAreHonoured) {
  const auto r =
      run("evaluate " + kExamples + "/three_link_low_re.json --json --direction y --segments 37");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["segments"], 37);
  EXPECT_EQ(j["direction"], "y");
  EXPECT_NEAR(j["efficiency"].get<double>(),
              std::abs(j["displacement"]["y"].get<double>()) / j["cost"].get<double>(), 1e-12);
}

TEST(Cli, EvaluatePrintsAReadableTable) {
  const auto r = run("evaluate " + kExamples + "/serpenoid_low_re_a4.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("displacement"), std::string::npos);
  EXPECT_NE(r.out.find("efficiency"), std::string::npos);
  EXPECT_NE(r.out.find("lie bracket"), std::string::npos);
}

TEST(Cli, MalformedFilesExitWithStatusTwoAndNameTheField) {
  std::ifstream in(std::string(SWIMBENCH_TEST_DATA) + "/malformed/expected_fields.txt");
  std::string line;
  int count = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string file, field;
    ls >> file >> field;
    const auto r =
        run("evaluate " + std::string(SWIMBENCH_TEST_DATA) + "/malformed/" + file + " --json");
    EXPECT_EQ(r.status, 2) << file;
    EXPECT_TRUE(r.out.empty()) << file << ": " << r.out;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    if (!field.empty()) {
      EXPECT_NE(r.err.find("'" + field + "'"), std::string::npos) << r.err;
    }
    ++count;
  }
  EXPECT_GE(count, 15);
}

// Gait files a reader accepts but no body can swim: refused with the reason, promptly (before,
// the first ran for minutes and the second ended in an integration failure with status 1).
// A gait file's JSON on one line, with an id beside it (the batch answers carry it back).
std::string batch_line(const std::string& file, const nlohmann::json& id) {
  std::ifstream in(file);
  nlohmann::json doc = nlohmann::json::parse(in);
  doc["id"] = id;
  return doc.dump();
}

std::vector<nlohmann::json> answers(const std::string& out) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// `evaluate --batch`: one answer per non-blank line, in order, numbered by input line; a good
// line answers exactly what `evaluate FILE --json` prints with the same options, a bad one an
// error naming the field, and the lines after it are still answered.
TEST(Cli, EvaluateBatchAnswersEveryLineAndNamesTheFieldOfABadOne) {
  const std::string data = std::string(SWIMBENCH_TEST_DATA);
  const fs::path input = fs::temp_directory_path() / ("batch-" + std::to_string(::getpid()));
  std::string bad_number = batch_line(kExamples + "/two_mode_low_re.json", "bad");
  bad_number.insert(bad_number.find("\"gait\":[[") + 9, "\"x\",");
  {
    std::ofstream f(input);
    f << batch_line(kExamples + "/serpenoid_low_re_a6.5.json", "a") << "\n\n"  // lines 1, 2
      << bad_number << "\n"                                                    // line 3
      << "not json at all\n"                                                   // line 4
      << batch_line(kExamples + "/three_link_low_re.json", 7) << "\n"          // line 5
      << batch_line(data + "/refused/amplitude_1e6.json", "huge") << "\n"      // line 6
      << "[1, 2]\n"                                                            // line 7
      << batch_line(kExamples + "/serpenoid_high_re_a6.5.json", "last");       // line 8, no \n
  }
  const auto r = run("evaluate --batch --segments 37 --direction y", input.string());
  fs::remove(input);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("4 of 7 lines refused"), std::string::npos) << r.err;
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 7u) << r.out;
  const std::vector<int> lines = {1, 3, 4, 5, 6, 7, 8};
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i]["line"], lines[i]) << a[i];
  const std::pair<std::size_t, std::string> good[] = {{0, "serpenoid_low_re_a6.5.json"},
                                                      {3, "three_link_low_re.json"},
                                                      {6, "serpenoid_high_re_a6.5.json"}};
  for (const auto& [i, file] : good) {
    const auto single =
        run("evaluate " + kExamples + "/" + file + " --json --segments 37 --direction y");
    ASSERT_EQ(single.status, 0) << single.err;
    EXPECT_EQ(a[i]["evaluation"], nlohmann::json::parse(single.out)) << file;
    EXPECT_FALSE(a[i].contains("error"));
  }
  EXPECT_EQ(a[0]["id"], "a");
  EXPECT_EQ(a[3]["id"], 7);
  EXPECT_EQ(a[1]["id"], "bad");
  EXPECT_EQ(a[1]["error"]["field"], "gait[0][0]");
  EXPECT_NE(a[1]["error"]["message"].get<std::string>().find("stdin line 3"), std::string::npos);
  EXPECT_NE(a[2]["error"]["message"].get<std::string>().find("not valid JSON"), std::string::npos);
  EXPECT_NE(a[4]["error"]["message"].get<std::string>().find("refused: "), std::string::npos);
  EXPECT_EQ(a[5]["error"]["message"], "stdin line 7: expected an object, got array");
}

TEST(Cli, EvaluateBatchOfGoodGaitsExitsZeroAndFileAndBatchDoNotMix) {
  const fs::path input = fs::temp_directory_path() / ("batch-ok-" + std::to_string(::getpid()));
  {
    std::ofstream f(input);
    for (int i = 0; i < 3; ++i) f << batch_line(kExamples + "/two_mode_low_re.json", i) << "\n";
  }
  const auto r = run("evaluate --batch", input.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(answers(r.out).size(), 3u);
  const auto both = run("evaluate --batch " + kExamples + "/two_mode_low_re.json", input.string());
  fs::remove(input);
  EXPECT_EQ(both.status, 2);
  EXPECT_TRUE(both.out.empty());
  EXPECT_NE(both.err.find("give no file"), std::string::npos) << both.err;
  const auto none = run("evaluate --json");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("a gait file is required"), std::string::npos) << none.err;
}

TEST(Cli, GaitsTheModelCannotIntegrateAreRefusedWithStatusTwo) {
  for (const char* file : {"amplitude_1e6.json", "amplitude_1e300.json"}) {
    const auto r =
        run("evaluate " + std::string(SWIMBENCH_TEST_DATA) + "/refused/" + file + " --json");
    EXPECT_EQ(r.status, 2) << file << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << file << ": " << r.out;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("refused: "), std::string::npos) << r.err;
  }
}

// The exit-status rule for every command the binary lists: --help exits 0 and lists the
// command's options; an unknown option exits 2 with the message on stderr and nothing on stdout
// (a script reading stdout must never take an error for a result).
TEST(Cli, EveryCommandAnswersHelpAndRefusesAnUnknownOption) {
  // The commands a help text lists under "Subcommands:", one per line.
  const auto listed = [](const std::string& help) {
    std::vector<std::string> names;
    const auto at = help.find("Subcommands:");
    if (at == std::string::npos) return names;
    std::istringstream lines(help.substr(at));
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
      std::istringstream words(line);
      std::string name;
      if (words >> name) names.push_back(name);
    }
    return names;
  };
  const auto top = run("--help");
  ASSERT_EQ(top.status, 0) << top.err;
  std::vector<std::string> commands = listed(top.out);
  int walked = 0;
  for (std::size_t i = 0; i < commands.size(); ++i) {  // grows with each command's own commands
    const std::string& name = commands[i];
    ++walked;
    const auto help = run(name + " --help");
    EXPECT_EQ(help.status, 0) << name << ": " << help.err;
    EXPECT_NE(help.out.find("--help"), std::string::npos) << name;
    for (const auto& sub : listed(help.out)) commands.push_back(name + " " + sub);
    const auto bad = run(name + " --no-such-option");
    EXPECT_EQ(bad.status, 2) << name;
    EXPECT_TRUE(bad.out.empty()) << name << ": " << bad.out;
    EXPECT_FALSE(bad.err.empty()) << name;  // CLI11 names a missing argument first, if any
  }
  EXPECT_GE(walked, 24) << "the command line's own subcommands (can dump, calibrate tank) too";
}

TEST(Cli, BadArgumentsAndMissingFilesExitWithStatusTwo) {
  EXPECT_EQ(run("evaluate /nonexistent/gait.json").status, 2);
  EXPECT_EQ(run("evaluate " + kExamples + "/serpenoid_low_re_a4.json --segments 1").status, 2);
  EXPECT_EQ(run("evaluate " + kExamples + "/serpenoid_low_re_a4.json --direction z").status, 2);
  EXPECT_EQ(run("evaluate").status, 2);
  EXPECT_EQ(run("no-such-command").status, 2);
  EXPECT_EQ(run("evaluate " + kExamples).status, 2);  // a directory
}

// A directory name longer than any file system holds (255 bytes a component) is bad input,
// named on stderr; it used to end in the catch-all's status 1.
TEST(Cli, APathTooLongForTheFileSystemIsBadInput) {
  const std::string dir = "/tmp/" + std::string(300, 'a');
  for (const std::string& args :
       {"report " + dir, "run " + kExamples + "/demo.yaml --out " + dir + " --resume",
        "run " + kExamples + "/demo.yaml --out " + dir, "demo --out " + dir + "/x"}) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("File name too long"), std::string::npos) << args;
    EXPECT_EQ(r.out.find("trial"), std::string::npos) << args;
  }
}

// An empty trials.sqlite is what a read-write sqlite3 probe of a starting run leaves: no store
// to report on, said as such, and the file is left as it was.
TEST(Cli, ReportOnAnEmptyStoreFileSaysThereIsNoStore) {
  const fs::path dir =
      fs::temp_directory_path() / ("swimbench-empty-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "trials.sqlite").flush();
  const auto r = run("report " + dir.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("no trial store"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(fs::file_size(dir / "trials.sqlite"), 0u);
  fs::remove_all(dir);
}

TEST(Cli, ExamplesTableCoversEveryShippedSwimmer) {
  const auto r = run("examples --segments 200 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(kExamples)) files += e.path().extension() == ".json";
  EXPECT_EQ(rows.size(), files);
  for (const auto& row : rows)
    if (row.contains("max_relative_deviation")) {
      EXPECT_LT(row["max_relative_deviation"].get<double>(), 0.005) << row["name"];
    }
}

}  // namespace

namespace {

TEST(CliOptimize, BadRequestsExitWithStatusTwoAndWriteNothing) {
  const fs::path dir = fs::temp_directory_path() / ("swimbench-opt-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "out.json").string();
  const std::vector<std::string> requests = {
      "--swimmer four-link",
      "--swimmer serpenoid --algorithm simplex",
      "--swimmer serpenoid --direction z",
      "--swimmer serpenoid --re medium",
      "--swimmer modes:0",
      "--swimmer three-link --init " + kExamples + "/serpenoid_low_re_a4.json",
      "--swimmer modes:2 --init " + std::string(SWIMBENCH_TEST_DATA) + "/malformed/not_json.json",
      "--swimmer serpenoid --clearance 0.5"};
  for (const auto& args : requests) {
    const auto r = run("optimize " + args + " --out " + out);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const auto r = run("optimize --swimmer serpenoid --out /nonexistent/dir/out.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// The written optimum, fed to evaluate, gives the efficiency its result object claims.
TEST(CliOptimize, WrittenOptimumEvaluatesToWhatItClaims) {
  const fs::path out =
      fs::temp_directory_path() / ("swimbench-opt-" + std::to_string(::getpid()) + ".json");
  const auto r =
      run("optimize --swimmer serpenoid --segments 40 --max-evaluations 30 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(out);
  const auto doc = nlohmann::json::parse(in);
  const auto& result = doc["result"];
  for (const char* key : {"efficiency", "displacement", "cost", "iterations", "evaluations",
                          "seconds", "algorithm", "termination"})
    EXPECT_TRUE(result.contains(key)) << key;
  EXPECT_EQ(result["algorithm"], "slsqp");
  const auto e = run("evaluate " + out.string() + " --segments 40 --json");
  ASSERT_EQ(e.status, 0) << e.err;
  const double claimed = result["efficiency"].get<double>();
  EXPECT_NEAR(nlohmann::json::parse(e.out)["efficiency"].get<double>(), claimed, 1e-7 * claimed);
  EXPECT_GT(claimed, 0.216);  // better than the amplitude-4 circle it starts from (anchor 0.216)
  fs::remove(out);
}

}  // namespace

namespace {

// The paper's comparison at low Re, coarse: the table, the orderings of conventions.md, the
// files and the figures.
TEST(CliReproduce, LowReComparisonHasThePapersShape) {
  const fs::path dir =
      fs::temp_directory_path() / ("swimbench-reproduce-" + std::to_string(::getpid()));
  const auto r = run("reproduce --quick --re low --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(dir / "reproduce.json");
  const auto report = nlohmann::json::parse(in);
  std::map<std::string, double> eta;
  for (const auto& row : report["table"]) {
    eta[row["swimmer"]] = row["efficiency"].get<double>();
    EXPECT_TRUE(fs::exists(dir / row["file"].get<std::string>())) << row["file"];
  }
  ASSERT_EQ(eta.size(), 5u);
  for (const auto& [name, value] : eta)
    if (name != "three-link") {
      EXPECT_LT(eta["three-link"], value) << name;  // three-link lowest
    }
  EXPECT_GT(eta["modes:2"], eta["serpenoid"]);        // co-design helps
  EXPECT_GT(eta["modes:2"], 0.98 * eta["flexible"]);  // two modes ~ flexible
  EXPECT_TRUE(report["nmse_two_mode_vs_flexible_low_re"].is_number());
  for (const char* png : {"fig5_efficiency.png", "fig6_curvature_low.png", "fig7_snapshots_low.png",
                          "fig3_connection.png"}) {
    std::ifstream f(dir / png, std::ios::binary);
    char magic[4] = {};
    f.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << png;
    EXPECT_TRUE(fs::exists(dir / fs::path(png).replace_extension(".json"))) << png;
  }
  // The numbers beside the figures: the bars are the table's efficiencies, and every body drawn
  // in the snapshots is one body length long (the body does not stretch: its chords add up to
  // just under 1).
  const auto data = [&](const char* name) {
    std::ifstream f(dir / name);
    return nlohmann::json::parse(f);
  };
  const auto bars = data("fig5_efficiency.json");
  int matched = 0;
  for (const auto& panel : bars["panels"])
    for (const auto& bar : panel["bars"]) {
      ASSERT_TRUE(eta.count(bar["swimmer"])) << bar;
      EXPECT_DOUBLE_EQ(bar["efficiency"].get<double>(), eta[bar["swimmer"]]);
      ++matched;
    }
  EXPECT_EQ(matched, 5);
  const auto snapshots = data("fig7_snapshots_low.json");  // kept: the loop walks into it
  for (const auto& swimmer : snapshots["swimmers"])
    for (const auto& snap : swimmer["snapshots"]) {
      double length = 0.0;
      const auto& body = snap["body"];
      for (std::size_t i = 1; i < body.size(); ++i)
        length += std::hypot(body[i][0].get<double>() - body[i - 1][0].get<double>(),
                             body[i][1].get<double>() - body[i - 1][1].get<double>());
      // Chords between the nodes of a curved body of length 1: never longer, and at 40 segments
      // short of it by (kappa h)^2 / 24 of each link, well under 1 %.
      EXPECT_LE(length, 1.0 + 1e-9) << swimmer["title"];
      EXPECT_GT(length, 0.99) << swimmer["title"];
    }
  const auto connection = data("fig3_connection.json");
  EXPECT_EQ(connection["connection_x"].size(), 100u);
  EXPECT_EQ(connection["connection_x"][0].size(), connection["s"].size());
  fs::remove_all(dir);
}

}  // namespace
