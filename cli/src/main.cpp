// boomrt: the desktop tool. Subcommands evaluate the boom and truck models from a
// machine file; see `boomrt --help`.
#include <cstdio>
#include <cstring>
#include <string>

#include "boomrt/version.hpp"
#include "cli_args.hpp"
#include "commands.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

const Command kCommands[] = {
    {"dynamics", boomrt::cli::cmd_dynamics,
     "joint forces and the boom's wrench on the truck for one (q, qd, qdd)"},
    {"loads", boomrt::cli::cmd_loads, "the truck's wheel loads and tip-over stability under the boom"},
    {"envelope", boomrt::cli::cmd_envelope, "stability margins as the turntable slews a full turn"},
    {"tip", boomrt::cli::cmd_tip, "the boom shape for a bucket-tip target that keeps the truck most stable"},
    {"sim", boomrt::cli::cmd_sim, "closed-loop simulation of boom, truck and ECU over CAN (scenarios)"},
};

void print_help() {
  std::printf("usage: boomrt COMMAND [options]   (boomrt COMMAND --help for its options)\n"
              "       boomrt --version\n\n"
              "commands:\n");
  for (const Command& c : kCommands) std::printf("  %-10s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
      std::strcmp(argv[1], "help") == 0) {
    print_help();
    return argc < 2 ? boomrt::cli::kUsageExitCode : 0;
  }
  if (std::strcmp(argv[1], "--version") == 0) {
    std::printf("boomrt %s\n", BOOMRT_VERSION_STRING);
    return 0;
  }
  for (const Command& c : kCommands) {
    if (std::strcmp(argv[1], c.name) == 0) return c.run(argc, argv);
  }
  std::fprintf(stderr, "boomrt: unknown command '%s' (see boomrt --help)\n", argv[1]);
  return boomrt::cli::kUsageExitCode;
}
