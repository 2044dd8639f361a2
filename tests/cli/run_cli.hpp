#pragma once
// Runs the boomrt tool of this build (BOOMRT_CLI) as a user would and captures
// what it prints.
#include <string>
#include <vector>

#include "run_process.hpp"
#include "temp_files.hpp"

namespace boomrt::test {

using CliResult = ProcessResult;

// `boomrt ARGS...`
inline CliResult run_cli(const std::vector<std::string>& args) { return run_tool(BOOMRT_CLI, args); }

}  // namespace boomrt::test
