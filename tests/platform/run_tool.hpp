#pragma once
// Runs one of the platform executables as a user would (through the cross
// emulator when there is one) and captures its exit code, stdout and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace boomrt::test {

struct ToolResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// args: already shell-quoted where needed.
inline ToolResult run_tool(const char* exe, const std::string& args) {
  const std::string dir = ::testing::TempDir();
  const std::string tag = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string out_path = dir + "/boomrt_platform_" + tag + ".out";
  const std::string err_path = dir + "/boomrt_platform_" + tag + ".err";
  const std::string cmd = std::string(BOOMRT_PLATFORM_LAUNCHER) + " '" + exe + "' " + args + " >'" + out_path +
                          "' 2>'" + err_path + "' </dev/null";
  const int status = std::system(cmd.c_str());
  ToolResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

}  // namespace boomrt::test
