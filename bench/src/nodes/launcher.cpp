// The launcher behind `swimbench launch FILE`: starts a set of nodes as child processes (the
// simulated set or the tank set), prefixes every line they print with the node's name, restarts a
// node that dies with a growing backoff, and shuts down in reverse order (SIGTERM, then SIGKILL
// after a grace period). A node may start `delay` seconds after the others (a tracker after the
// camera that writes its calibration). With a log folder it keeps each node's lines in
// NAME.log and its own in launch.log, every line time-stamped. Small, in the spirit of procman
// and roslaunch.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <utility>

#include "node_support.hpp"
#include "swimbench/bench/nodes/channel_prefix.hpp"
#include "swimbench/bench/nodes/launch_file.hpp"
#include "swimbench/bench/nodes/launcher.hpp"
#include "swimbench/bench/nodes/node_log.hpp"

namespace swimbench::bench {
namespace {

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A node's name as a file name: what a file system or a path would misread becomes '_'.
std::string log_file_name(const std::string& node) {
  std::string name = node.empty() ? "_" : node;
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  if (name[0] == '.') name[0] = '_';
  return name + ".log";
}

// Where the launcher keeps logs; without a folder it keeps nothing (descriptors stay -1).
class LogFolder {
 public:
  explicit LogFolder(std::string dir) : dir_(std::move(dir)) {
    if (dir_.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw std::runtime_error(dir_ + ": cannot keep logs here: " + ec.message());
    launch_ = open("launch");
  }
  ~LogFolder() {
    if (launch_ >= 0) ::close(launch_);
  }
  LogFolder(const LogFolder&) = delete;
  LogFolder& operator=(const LogFolder&) = delete;

  int open(const std::string& node) const {
    if (dir_.empty()) return -1;
    const std::string path = dir_ + "/" + log_file_name(node);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
    return fd;
  }
  // A node's line as it came, when it carries the node log's stamp; else stamped now, as RAW
  // (a library's message, a crash report: printed outside the node's log).
  static void keep(int fd, const std::string& line) {
    if (fd < 0) return;
    std::string out =
        node::parse_wall_clock_stamp(line)
            ? line
            : node::wall_clock_stamp(std::chrono::system_clock::now()) + " RAW " + line;
    out += '\n';
    if (::write(fd, out.data(), out.size()) < 0) {
    }  // a log that cannot be written must not stop the launcher
  }
  // The launcher's own line: on standard output and in launch.log.
  void announce(const std::string& text) const {
    std::cout << "[launch] " << text << std::endl;
    if (launch_ >= 0)
      keep(launch_,
           node::wall_clock_stamp(std::chrono::system_clock::now()) + " INFO [launch] " + text);
  }

 private:
  std::string dir_;
  int launch_ = -1;
};

// A launch file's entry, and what the launcher knows of its process.
struct Node : LaunchEntry {
  explicit Node(LaunchEntry e) : LaunchEntry(std::move(e)) {}
  bool started = false;
  pid_t pid = -1;
  int out = -1;  // read end of the node's stdout+stderr
  int log = -1;  // the node's kept log, or -1
  std::string partial;
  int restarts = 0;
  double backoff = 0.5;
  double start_at = 0;  // when to (re)start, if not running
};

void start(Node& n, const std::string& self, const LogFolder& logs) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    std::vector<char*> argv;
    // "swimbench" means this very binary, so a launch file works from any build tree.
    const std::string program = n.command[0] == "swimbench" ? self : n.command[0];
    argv.push_back(const_cast<char*>(program.c_str()));
    for (std::size_t i = 1; i < n.command.size(); ++i)
      argv.push_back(const_cast<char*>(n.command[i].c_str()));
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    std::fprintf(stderr, "cannot start %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(fds[1]);
  n.pid = pid;
  n.out = fds[0];
  n.started = true;
  logs.announce("started " + n.name + " (pid " + std::to_string(pid) + ")");
}

void emit(Node& n, const std::string& line) {
  std::cout << "[" << n.name << "] " << line << "\n";
  LogFolder::keep(n.log, line);
}

// Reads what the node printed; `all`: until its end (the node has exited), the last unfinished
// line included.
void drain(Node& n, bool all) {
  char buf[4096];
  for (;;) {
    pollfd p{n.out, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0 && !all) break;
    const ssize_t k = ::read(n.out, buf, sizeof buf);
    if (k <= 0) break;
    n.partial.append(buf, static_cast<std::size_t>(k));
    std::size_t nl;
    while ((nl = n.partial.find('\n')) != std::string::npos) {
      emit(n, n.partial.substr(0, nl));
      n.partial.erase(0, nl + 1);
    }
  }
  if (all && !n.partial.empty()) {
    emit(n, n.partial);
    n.partial.clear();
  }
  std::cout.flush();
}

// A node that has exited: its last lines read, restarted after its backoff if it restarts.
void reap(Node& n, int status, const LogFolder& logs) {
  drain(n, true);
  ::close(n.out);
  n.pid = -1;
  const std::string how = WIFSIGNALED(status)
                              ? "killed by signal " + std::to_string(WTERMSIG(status))
                              : "exited with status " + std::to_string(WEXITSTATUS(status));
  if (n.restart) {
    n.start_at = seconds_now() + n.backoff;
    std::ostringstream backoff;
    backoff << n.backoff;
    logs.announce(n.name + " " + how + "; restarting in " + backoff.str() + " s");
    n.backoff = std::min(10.0, n.backoff * 2);
  } else {
    logs.announce(n.name + " " + how + "; not restarted");
  }
}

// Shut down in reverse order: the last started first (the bench before the plant it drives).
void stop_all(std::vector<Node>& nodes, const LogFolder& logs) {
  for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {
    Node& n = *it;
    if (n.pid <= 0) continue;
    ::kill(n.pid, SIGTERM);
    int status = 0;
    const double deadline = seconds_now() + 2.0;
    while (::waitpid(n.pid, &status, WNOHANG) == 0 && seconds_now() < deadline) {
      drain(n, false);
      ::usleep(10000);
    }
    if (::waitpid(n.pid, &status, WNOHANG) == 0) {
      ::kill(n.pid, SIGKILL);
      ::waitpid(n.pid, &status, 0);
      logs.announce(n.name + " did not stop in 2 s: killed");
    }
    drain(n, true);
    ::close(n.out);
    logs.announce("stopped " + n.name);
  }
}

}  // namespace

int run_launch(const std::string& path, double seconds, const std::string& log_dir) {
  const LaunchFile file = read_launch_file(path);
  const LogFolder logs(log_dir.empty() ? file.log_dir : log_dir);
  // The command line's (or the environment's) prefix wins; the nodes inherit it.
  if (node::channel_prefix().empty() && !file.channel_prefix.empty())
    node::set_channel_prefix(file.channel_prefix);
  if (!node::channel_prefix().empty())
    logs.announce("channel prefix " + node::channel_prefix() + " for every node");
  std::vector<Node> nodes;
  for (const LaunchEntry& e : file.nodes) nodes.emplace_back(e);
  for (auto& n : nodes) n.log = logs.open(n.name);
  char self[4096];
  const ssize_t len = ::readlink("/proc/self/exe", self, sizeof self - 1);
  const std::string me = len > 0 ? std::string(self, static_cast<std::size_t>(len)) : "swimbench";
  std::signal(SIGINT, node::on_stop_signal);
  std::signal(SIGTERM, node::on_stop_signal);
  const double t0 = seconds_now();
  for (auto& n : nodes) {
    if (n.delay > 0)
      n.start_at = t0 + n.delay;
    else
      start(n, me, logs);
  }
  while (!node::stop_flag() && (seconds <= 0 || seconds_now() - t0 < seconds)) {
    std::vector<pollfd> fds;
    for (auto& n : nodes) {
      if (n.pid > 0) fds.push_back({n.out, POLLIN, 0});
    }
    ::poll(fds.data(), fds.size(), 50);
    for (auto& n : nodes) {
      if (n.pid > 0) drain(n, false);
      int status = 0;
      if (n.pid > 0 && ::waitpid(n.pid, &status, WNOHANG) == n.pid) reap(n, status, logs);
      if (n.pid < 0 && (n.restart || !n.started) && n.start_at > 0 && seconds_now() >= n.start_at) {
        n.start_at = 0;
        if (n.started) ++n.restarts;
        start(n, me, logs);
      }
    }
  }
  stop_all(nodes, logs);
  for (auto& n : nodes)
    if (n.log >= 0) ::close(n.log);
  return 0;
}

}  // namespace swimbench::bench
