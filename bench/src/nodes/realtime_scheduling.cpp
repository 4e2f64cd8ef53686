#include "realtime_scheduling.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace swimbench::bench::node {

RealtimeResult enter_realtime(int priority) {
  RealtimeResult r;
  sched_param p{};
  p.sched_priority = priority;
  if (::sched_setscheduler(0, SCHED_FIFO, &p) != 0) {
    const int e = errno;
    r.problem = "SCHED_FIFO at priority " + std::to_string(priority) + ": " + std::strerror(e);
    if (e == EPERM) r.problem += " (needs root, CAP_SYS_NICE or a real-time limit: ulimit -r)";
    return r;
  }
  r.scheduled = true;
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    r.problem = std::string("memory not locked: ") + std::strerror(errno) +
                " (ulimit -l); page faults may still delay a tick";
  return r;
}

}  // namespace swimbench::bench::node
