// The launcher behind `swimbench launch FILE`: starts a set of nodes as child processes (the
// simulated set or the tank set), prefixes every line they print with the node's name, restarts a
// node that dies with a growing backoff, and shuts down in reverse order (SIGTERM, then SIGKILL
// after a grace period). A node may start `delay` seconds after the others (a tracker after the
// camera that writes its calibration). Small, in the spirit of procman and roslaunch.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <utility>

#include "node_support.hpp"
#include "swimbench/bench/nodes/launch_file.hpp"
#include "swimbench/bench/nodes/launcher.hpp"

namespace swimbench::bench {
namespace {

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A launch file's entry, and what the launcher knows of its process.
struct Node : LaunchEntry {
  explicit Node(LaunchEntry e) : LaunchEntry(std::move(e)) {}
  bool started = false;
  pid_t pid = -1;
  int out = -1;  // read end of the node's stdout+stderr
  std::string partial;
  int restarts = 0;
  double backoff = 0.5;
  double start_at = 0;  // when to (re)start, if not running
};

void start(Node& n, const std::string& self) {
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
  std::cout << "[launch] started " << n.name << " (pid " << pid << ")" << std::endl;
}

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
      std::cout << "[" << n.name << "] " << n.partial.substr(0, nl) << "\n";
      n.partial.erase(0, nl + 1);
    }
  }
  std::cout.flush();
}

}  // namespace

int run_launch(const std::string& path, double seconds) {
  std::vector<Node> nodes;
  for (const LaunchEntry& e : read_launch_file(path)) nodes.emplace_back(e);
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
      start(n, me);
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
      if (n.pid > 0 && ::waitpid(n.pid, &status, WNOHANG) == n.pid) {
        drain(n, true);
        ::close(n.out);
        n.pid = -1;
        const std::string how = WIFSIGNALED(status)
                                    ? "killed by signal " + std::to_string(WTERMSIG(status))
                                    : "exited with status " + std::to_string(WEXITSTATUS(status));
        if (n.restart) {
          n.start_at = seconds_now() + n.backoff;
          std::cout << "[launch] " << n.name << " " << how << "; restarting in " << n.backoff
                    << " s" << std::endl;
          n.backoff = std::min(10.0, n.backoff * 2);
        } else {
          std::cout << "[launch] " << n.name << " " << how << "; not restarted" << std::endl;
        }
      }
      if (n.pid < 0 && (n.restart || !n.started) && n.start_at > 0 && seconds_now() >= n.start_at) {
        n.start_at = 0;
        if (n.started) ++n.restarts;
        start(n, me);
      }
    }
  }
  // Shut down in reverse order: the last started first (the bench before the plant it drives).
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
      std::cout << "[launch] " << n.name << " did not stop in 2 s: killed" << std::endl;
    }
    drain(n, true);
    ::close(n.out);
    std::cout << "[launch] stopped " << n.name << std::endl;
  }
  return 0;
}

}  // namespace swimbench::bench
