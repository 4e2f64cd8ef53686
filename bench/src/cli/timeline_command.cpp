// `swimbench timeline LOG...`: node logs, lcm-logger logs and candump -l logs on one time axis
// (nodes/log_timeline.hpp), a line per entry: time, file, what it says.
#include <iostream>
#include <memory>
#include <vector>

#include "swimbench/bench/commands.hpp"
#include "swimbench/bench/nodes/log_timeline.hpp"
#include "swimbench/bench/nodes/node_log.hpp"

namespace swimbench::bench {
namespace {

struct TimelineArguments {
  std::vector<std::string> logs;
  std::vector<std::string> channels;
  std::string from, to;
};

int run_timeline(const TimelineArguments& a) {
  TimelineOptions o;
  o.channels.insert(a.channels.begin(), a.channels.end());
  const auto bound = [](const std::string& text, std::int64_t& into) {
    if (text.empty()) return true;
    const auto t = parse_time_argument(text);
    if (!t) {
      std::cerr << "swimbench timeline: '" << text
                << "': expected a stamp (2026-12-19T17:40:01.000000Z) or seconds since the epoch\n";
      return false;
    }
    into = *t;
    return true;
  };
  if (!bound(a.from, o.from_utime) || !bound(a.to, o.to_utime)) return 2;
  const Timeline t = merge_logs(a.logs, o);
  std::size_t width = 0;
  for (const auto& e : t.entries) width = std::max(width, e.source.size());
  for (const auto& e : t.entries) {
    std::cout << node::wall_clock_stamp(
                     std::chrono::system_clock::time_point(std::chrono::microseconds(e.utime)))
              << "  " << e.source << std::string(width - e.source.size(), ' ') << "  " << e.text
              << "\n";
  }
  for (const auto& n : t.notes) std::cerr << "swimbench timeline: " << n << "\n";
  return 0;
}

}  // namespace

void add_timeline_command(CLI::App& app, int& status) {
  auto a = std::make_shared<TimelineArguments>();
  CLI::App* c = app.add_subcommand(
      "timeline", "Merge node logs, lcm-logger logs and candump -l logs in time order");
  c->add_option("logs", a->logs, "node logs (launch --log-dir), lcm-logger logs, candump -l logs")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--channel", a->channels, "only these LCM channels (repeat for several)");
  c->add_option("--from", a->from, "from this time (a log's stamp, or seconds since the epoch)");
  c->add_option("--to", a->to, "up to this time");
  c->callback([a, &status] {
    try {
      status = run_timeline(*a);
    } catch (const TimelineError& e) {
      std::cerr << "swimbench timeline: " << e.what() << "\n";
      status = 2;
    }
  });
}

}  // namespace swimbench::bench
