#pragma once
// Real-time set-up of the calling thread, done once before the loop: SCHED_FIFO at a
// configurable priority, mlockall(MCL_CURRENT | MCL_FUTURE), a prefaulted stack,
// optional CPU affinity, and /dev/cpu_dma_latency held at 0 (as cyclictest does).
// Each step reports what it obtained. Without privileges (EPERM) one line on stderr
// says so, once per process, and the program runs on without them.
#include <cstddef>
#include <cstdio>

namespace boomrt::platform {

struct RealtimeConfig {
  bool sched_fifo = true;
  int priority = 80;                    // SCHED_FIFO 1..99
  bool lock_memory = true;
  std::size_t prefault_stack_kib = 256;  // touched after mlockall; clamped below RLIMIT_STACK
  int cpu = -1;                         // -1: no affinity
  bool hold_cpu_dma_latency = true;     // keep /dev/cpu_dma_latency at 0 us while alive
};

struct RealtimeReport {
  bool sched_fifo = false;         // SCHED_FIFO obtained
  int priority = 0;                // the priority obtained (0 when not FIFO)
  int sched_errno = 0;
  bool memory_locked = false;
  int mlock_errno = 0;
  std::size_t stack_prefaulted_kib = 0;
  bool affinity_set = false;
  int cpu = -1;
  int affinity_errno = 0;
  bool cpu_dma_latency_held = false;
  int cpu_dma_latency_errno = 0;
  bool privilege_warning_printed = false;

  // Everything the config asked for was obtained.
  bool complete(const RealtimeConfig& asked) const noexcept;
};

// Applies config to the calling thread. diagnostics: where the one warning line
// goes (stderr by default; nullptr keeps quiet). Never aborts.
RealtimeReport setup_realtime(const RealtimeConfig& config, std::FILE* diagnostics = stderr) noexcept;

// Touches kib KiB of stack below the caller's frame so later ticks take no page
// faults there. Returns the KiB touched (at most 64 MiB, and 64 KiB under RLIMIT_STACK).
std::size_t prefault_stack(std::size_t kib) noexcept;

// One line: "SCHED_FIFO 80, memory locked, stack 256 KiB, cpu 1, cpu_dma_latency 0".
void print_realtime_report(std::FILE* out, const RealtimeReport& report) noexcept;

// Releases /dev/cpu_dma_latency (closing the descriptor restores the default).
void release_cpu_dma_latency() noexcept;

}  // namespace boomrt::platform
