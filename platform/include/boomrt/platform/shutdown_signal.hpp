#pragma once
// Clean shutdown on SIGINT/SIGTERM: sigaction sets one lock-free atomic flag that
// the loop reads between ticks, so the running tick finishes and run() returns.
// No SA_RESTART: a signal wakes clock_nanosleep (EINTR) at once. SA_RESETHAND: a
// second signal gets the default action, so a wedged process can still be stopped.
#include <atomic>

namespace boomrt::platform {

// Installs the handlers for SIGINT and SIGTERM; false (errno set) if sigaction fails.
bool install_shutdown_handlers() noexcept;

// The flag PeriodicLoop::run() watches.
const std::atomic<bool>& shutdown_flag() noexcept;
bool shutdown_requested() noexcept;
// The signal that set the flag (0 when none).
int shutdown_signal_number() noexcept;
// Clears the flag (tests; a supervisor restarting the loop in-process).
void clear_shutdown_request() noexcept;

}  // namespace boomrt::platform
