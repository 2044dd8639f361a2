#include "boomrt/platform/realtime_setup.hpp"

#include <alloca.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace boomrt::platform {

namespace {
bool g_warned = false;         // the privilege line is printed once per process
int g_dma_latency_fd = -1;

bool is_privilege_error(int e) { return e == EPERM || e == EACCES; }
// RLIMIT_MEMLOCK too small for mlockall(MCL_FUTURE) as an unprivileged user.
bool is_lock_limit_error(int e) { return e == ENOMEM || e == EAGAIN; }
}  // namespace

bool RealtimeReport::complete(const RealtimeConfig& asked) const noexcept {
  return (!asked.sched_fifo || sched_fifo) && (!asked.lock_memory || memory_locked) &&
         (asked.cpu < 0 || affinity_set) && (!asked.hold_cpu_dma_latency || cpu_dma_latency_held);
}

std::size_t prefault_stack(std::size_t kib) noexcept {
  constexpr std::size_t kMaxKib = 64 * 1024;  // also when RLIMIT_STACK is unlimited
  if (kib > kMaxKib) kib = kMaxKib;
  rlimit limit{};
  if (getrlimit(RLIMIT_STACK, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const std::size_t cap_kib = static_cast<std::size_t>(limit.rlim_cur / 1024);
    const std::size_t usable = cap_kib > 128 ? cap_kib - 64 : 0;
    if (kib > usable) kib = usable;
  }
  if (kib == 0) return 0;
  // alloca grows this frame by kib KiB; writing one byte per page faults it in
  // (and, after mlockall(MCL_FUTURE), locks it).
  auto* p = static_cast<volatile std::uint8_t*>(alloca(kib * 1024));
  const long page = sysconf(_SC_PAGESIZE);
  const std::size_t step = page > 0 ? static_cast<std::size_t>(page) : 4096;
  for (std::size_t off = 0; off < kib * 1024; off += step) p[off] = 0;
  return kib;
}

void release_cpu_dma_latency() noexcept {
  if (g_dma_latency_fd >= 0) {
    ::close(g_dma_latency_fd);
    g_dma_latency_fd = -1;
  }
}

RealtimeReport setup_realtime(const RealtimeConfig& config, std::FILE* diagnostics) noexcept {
  RealtimeReport r;
  bool privilege_missing = false;
  char missing[160] = {0};
  auto note_missing = [&](const char* what) {
    privilege_missing = true;
    if (missing[0] != '\0') std::strncat(missing, ", ", sizeof(missing) - std::strlen(missing) - 1);
    std::strncat(missing, what, sizeof(missing) - std::strlen(missing) - 1);
  };

  if (config.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      r.memory_locked = true;
    } else {
      r.mlock_errno = errno;
      if (is_privilege_error(r.mlock_errno) || is_lock_limit_error(r.mlock_errno)) {
        note_missing("mlockall (CAP_IPC_LOCK or ulimit -l)");
      }
    }
  }
  if (config.prefault_stack_kib > 0) r.stack_prefaulted_kib = prefault_stack(config.prefault_stack_kib);

  if (config.sched_fifo) {
    const int lo = sched_get_priority_min(SCHED_FIFO);
    const int hi = sched_get_priority_max(SCHED_FIFO);
    if (config.priority < lo || config.priority > hi) {
      r.sched_errno = EINVAL;
      if (diagnostics != nullptr) {
        std::fprintf(diagnostics, "boomrt: SCHED_FIFO priority %d outside %d..%d; not applied\n",
                     config.priority, lo, hi);
      }
    } else {
      sched_param param{};
      param.sched_priority = config.priority;
      const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
      if (rc == 0) {
        r.sched_fifo = true;
        r.priority = config.priority;
      } else {
        r.sched_errno = rc;
        if (is_privilege_error(rc)) note_missing("SCHED_FIFO (CAP_SYS_NICE or rtprio limit)");
      }
    }
  }

  if (config.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (config.cpu >= CPU_SETSIZE) {
      r.affinity_errno = EINVAL;
    } else {
      CPU_SET(static_cast<std::size_t>(config.cpu), &set);
      const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
      if (rc == 0) {
        r.affinity_set = true;
        r.cpu = config.cpu;
      } else {
        r.affinity_errno = rc;
      }
    }
    if (!r.affinity_set && diagnostics != nullptr) {
      std::fprintf(diagnostics, "boomrt: cannot pin to CPU %d: %s\n", config.cpu,
                   std::strerror(r.affinity_errno));
    }
  }

  if (config.hold_cpu_dma_latency) {
    if (g_dma_latency_fd >= 0) {
      r.cpu_dma_latency_held = true;
    } else {
      const int fd = ::open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC);
      const std::int32_t zero_us = 0;
      if (fd >= 0 && ::write(fd, &zero_us, sizeof(zero_us)) == static_cast<ssize_t>(sizeof(zero_us))) {
        g_dma_latency_fd = fd;  // the request holds while the descriptor is open
        r.cpu_dma_latency_held = true;
      } else {
        r.cpu_dma_latency_errno = errno;
        if (fd >= 0) ::close(fd);
        // A missing file (containers, some kernels) is not a privilege problem.
        if (is_privilege_error(r.cpu_dma_latency_errno)) note_missing("/dev/cpu_dma_latency");
      }
    }
  }

  if (privilege_missing && !g_warned) {
    g_warned = true;
    r.privilege_warning_printed = true;
    if (diagnostics != nullptr) {
      std::fprintf(diagnostics, "boomrt: no real-time privileges for %s; running without them\n", missing);
    }
  }
  return r;
}

void print_realtime_report(std::FILE* out, const RealtimeReport& r) noexcept {
  if (out == nullptr) return;
  if (r.sched_fifo) {
    std::fprintf(out, "SCHED_FIFO %d", r.priority);
  } else {
    std::fprintf(out, "SCHED_OTHER");
  }
  std::fprintf(out, ", memory %s, stack %zu KiB prefaulted", r.memory_locked ? "locked" : "not locked",
               r.stack_prefaulted_kib);
  if (r.affinity_set) {
    std::fprintf(out, ", cpu %d", r.cpu);
  } else {
    std::fprintf(out, ", any cpu");
  }
  std::fprintf(out, ", cpu_dma_latency %s\n", r.cpu_dma_latency_held ? "0 us" : "default");
}

}  // namespace boomrt::platform
