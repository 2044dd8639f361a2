#pragma once
// The boomrt tool's subcommands. Each returns the process exit code:
// 0 success, 2 bad input (arguments or configuration), 1 anything else.
namespace boomrt::cli {

int cmd_dynamics(int argc, char** argv);
int cmd_loads(int argc, char** argv);
int cmd_envelope(int argc, char** argv);
int cmd_sim(int argc, char** argv);
int cmd_tip(int argc, char** argv);

}  // namespace boomrt::cli
