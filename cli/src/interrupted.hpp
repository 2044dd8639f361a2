#pragma once
// A subcommand stopped by SIGINT/SIGTERM (the platform's shutdown flag): it says so
// on stderr and exits 128 + the signal, as a shell reports a process the signal ended.
#include <cstdio>

#include "boomrt/platform/shutdown_signal.hpp"

namespace boomrt::cli {

inline int interrupted_exit(const char* command, const char* what) {
  const int sig = platform::shutdown_signal_number();
  std::fprintf(stderr, "boomrt %s: interrupted by signal %d%s\n", command, sig, what);
  return 128 + sig;
}

}  // namespace boomrt::cli
