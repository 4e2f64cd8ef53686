#pragma once
// One commander at a time: while a process runs an experiment its directory is locked (an
// advisory lock on DIR/lock, which the kernel drops when the process ends, however it ends), so
// a second `run` or `run --resume` on it is refused with the holder's PID instead of
// interleaving its trials in the same store.
#include <filesystem>

namespace swimbench::bench {

class ExperimentLock {
 public:
  // Throws ExperimentError naming the holder's PID when another process holds the lock.
  explicit ExperimentLock(const std::filesystem::path& dir);
  ~ExperimentLock();
  ExperimentLock(const ExperimentLock&) = delete;
  ExperimentLock& operator=(const ExperimentLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace swimbench::bench
