#pragma once
// Runs the boomrt tool as a user would and captures what it prints.
#include <sys/wait.h>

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

// Runs `boomrt ARGS` (ARGS already shell-quoted by the caller where needed).
inline CliResult run_cli(const std::string& args) {
  const std::string dir = ::testing::TempDir();
  const std::string out_path = dir + "/boomrt_cli_stdout.txt";
  const std::string err_path = dir + "/boomrt_cli_stderr.txt";
  const std::string cmd = std::string("'") + BOOMRT_CLI + "' " + args + " >'" + out_path + "' 2>'" + err_path + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  return r;
}

inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace boomrt::test
