#pragma once
// Runs the boomrt tool as a user would and captures what it prints.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace boomrt::test {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Files unique to this process and call: ctest runs the test cases in parallel.
inline std::string unique_temp(const std::string& name) {
  static int calls = 0;
  return ::testing::TempDir() + "/boomrt_" + std::to_string(::getpid()) + "_" + std::to_string(++calls) + "_" + name;
}

// `exe ARGS`: the boomrt tool at another path (a copy of it, elsewhere).
inline CliResult run_exe(const std::string& exe, const std::string& args) {
  const std::string out_path = unique_temp("stdout.txt");
  const std::string err_path = unique_temp("stderr.txt");
  // BOOMRT_CLI_LAUNCHER runs the tool under the cross build's emulator (qemu-user).
  const std::string cmd = std::string(BOOMRT_CLI_LAUNCHER) + "'" + exe + "' " + args + " >'" + out_path + "' 2>'" + err_path + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  return r;
}

// Runs `boomrt ARGS` (ARGS already shell-quoted by the caller where needed).
inline CliResult run_cli(const std::string& args) { return run_exe(BOOMRT_CLI, args); }

inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = unique_temp(name);
  std::ofstream(path) << text;
  return path;
}

}  // namespace boomrt::test
