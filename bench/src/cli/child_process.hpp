#pragma once
// A child program started with an argument vector, no shell between: a path with spaces or
// quotes is one argument as it is.
#include <sys/types.h>

#include <string>
#include <vector>

namespace swimbench::bench {

// Starts `args` (args[0] a path, or a name looked up on PATH) with its standard output and error
// into `output`, created or truncated ("/dev/null" discards them). Its PID; std::runtime_error
// naming the program and the reason when it cannot start.
pid_t start_child(const std::vector<std::string>& args, const std::string& output);

// Waits for it: its exit status, or -1 if it did not exit normally.
int wait_child(pid_t pid);

}  // namespace swimbench::bench
