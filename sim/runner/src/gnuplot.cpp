#include "boomrt/sim/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

extern char** environ;

namespace boomrt::cli {
namespace {

void remove_tmp_files(const std::vector<std::string>& pngs) {
  for (const std::string& png : pngs) std::remove((png + ".tmp").c_str());
}

bool stop_requested(const std::atomic<bool>* stop) {
  return stop != nullptr && stop->load(std::memory_order_relaxed);
}

// Waits for the child; when `stop` turns true first, ends it. The wait polls so a
// signal that does not reach the child (kill -INT of this process alone) still
// stops the plot.
int wait_child(pid_t pid, const std::atomic<bool>* stop, bool& interrupted) {
  interrupted = false;
  int status = 0;
  while (true) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (r < 0 && errno != EINTR) return -1;
    if (!interrupted && stop_requested(stop)) {
      interrupted = true;
      kill(pid, SIGTERM);
    }
    const timespec nap{0, 10 * 1000 * 1000};
    nanosleep(&nap, nullptr);
  }
}

}  // namespace

std::string gnuplot_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "''";  // gnuplot's escape inside single quotes
    } else if (c == '\n') {
      q += ' ';
    } else {
      q += c;
    }
  }
  return q + "'";
}

PlotOutcome run_gnuplot(const std::string& script_path, const std::vector<std::string>& pngs,
                        const std::atomic<bool>* stop, std::string& error) {
  if (stop_requested(stop)) {
    error = "interrupted by a signal before plotting";
    return PlotOutcome::kInterrupted;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // gnuplot's stdout joins stderr; it reads nothing from ours.
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::string program = "gnuplot";
  std::string script = script_path;  // argv, no shell: the path needs no quoting
  char* argv[] = {program.data(), script.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = std::string("cannot run gnuplot (is Debian's gnuplot installed?): ") + std::strerror(rc);
    return PlotOutcome::kFailed;
  }
  bool interrupted = false;
  const int status = wait_child(pid, stop, interrupted);
  if (interrupted || stop_requested(stop)) {
    remove_tmp_files(pngs);
    error = "interrupted by a signal while plotting";
    return PlotOutcome::kInterrupted;
  }
  if (status < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    remove_tmp_files(pngs);
    error = status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 127
                ? "gnuplot not found (is Debian's gnuplot installed?)"
                : "gnuplot failed (its messages are above)";
    return PlotOutcome::kFailed;
  }
  for (const std::string& png : pngs) {
    const std::string tmp = png + ".tmp";
    if (std::rename(tmp.c_str(), png.c_str()) != 0) {
      remove_tmp_files(pngs);
      error = "cannot write " + png + ": " + std::strerror(errno);
      return PlotOutcome::kFailed;
    }
  }
  return PlotOutcome::kDrawn;
}

}  // namespace boomrt::cli
