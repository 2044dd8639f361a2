#include "boomrt/platform/shutdown_signal.hpp"

#include <csignal>

#include <signal.h>

namespace boomrt::platform {

namespace {
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is written from a signal handler");
static_assert(std::atomic<int>::is_always_lock_free, "the signal number is written from a signal handler");
std::atomic<bool> g_shutdown{false};
std::atomic<int> g_signal{0};

extern "C" void on_shutdown_signal(int signal_number) {
  g_signal.store(signal_number, std::memory_order_relaxed);
  g_shutdown.store(true, std::memory_order_relaxed);
}
}  // namespace

bool install_shutdown_handlers() noexcept {
  struct sigaction action {};
  action.sa_handler = on_shutdown_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // no SA_RESTART: the sleep returns EINTR at once
  return sigaction(SIGINT, &action, nullptr) == 0 && sigaction(SIGTERM, &action, nullptr) == 0;
}

const std::atomic<bool>& shutdown_flag() noexcept { return g_shutdown; }
bool shutdown_requested() noexcept { return g_shutdown.load(std::memory_order_relaxed); }
int shutdown_signal_number() noexcept { return g_signal.load(std::memory_order_relaxed); }

void clear_shutdown_request() noexcept {
  g_signal.store(0, std::memory_order_relaxed);
  g_shutdown.store(false, std::memory_order_relaxed);
}

}  // namespace boomrt::platform
