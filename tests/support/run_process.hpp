#pragma once
// Runs a program as a user would and captures what it says: argv as a vector (no
// shell between, so no quoting), stdin from /dev/null, stdout and stderr apart.
#include <string>
#include <vector>

namespace boomrt::test {

struct ProcessResult {
  int exit_code = -1;  // the exit status; 128 + signal when a signal ended it (as a shell says)
  int signal = 0;      // the signal that ended it, 0 when it exited
  std::string out;     // stdout
  std::string err;     // stderr
};

// Runs argv[0] (a path, or a name looked up on PATH) with argv; waits for it.
ProcessResult run_process(const std::vector<std::string>& argv);

// Runs an executable of this build with args: through the cross build's emulator
// (qemu-user) when there is one, directly otherwise.
ProcessResult run_tool(const std::string& exe, const std::vector<std::string>& args);

// argv joined by spaces, for a failure message.
std::string command_line(const std::vector<std::string>& argv);

// True when name is a program on PATH (for a test of an optional external tool).
bool on_path(const std::string& name);

}  // namespace boomrt::test
