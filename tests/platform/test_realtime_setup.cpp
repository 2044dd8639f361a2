// Real-time set-up paths that a test can take without changing the test process's
// scheduling: refused arguments are reported with a message, the stack prefault
// touches what was asked, and a report says exactly what was obtained.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdio>
#include <string>

#include "boomrt/platform/realtime_setup.hpp"

namespace boomrt::platform {
namespace {

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[512];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof(buf), f)) > 0) s.append(buf, n);
  return s;
}

RealtimeConfig nothing() {
  RealtimeConfig c;
  c.sched_fifo = false;
  c.lock_memory = false;
  c.prefault_stack_kib = 0;
  c.hold_cpu_dma_latency = false;
  return c;
}

TEST(RealtimeSetup, OutOfRangePriorityIsRefusedWithAMessage) {
  std::FILE* diag = std::tmpfile();
  ASSERT_NE(diag, nullptr);
  RealtimeConfig c = nothing();
  c.sched_fifo = true;
  c.priority = 0;  // SCHED_FIFO is 1..99
  const RealtimeReport r = setup_realtime(c, diag);
  EXPECT_FALSE(r.sched_fifo);
  EXPECT_EQ(r.priority, 0);
  EXPECT_EQ(r.sched_errno, EINVAL);
  EXPECT_FALSE(r.complete(c));
  const std::string text = read_all(diag);
  EXPECT_NE(text.find("priority 0 outside 1..99"), std::string::npos) << text;
  std::fclose(diag);
}

TEST(RealtimeSetup, NothingAskedIsComplete) {
  const RealtimeConfig c = nothing();
  const RealtimeReport r = setup_realtime(c, nullptr);
  EXPECT_TRUE(r.complete(c));
  EXPECT_FALSE(r.sched_fifo);
  EXPECT_FALSE(r.memory_locked);
  EXPECT_EQ(r.stack_prefaulted_kib, 0U);
  EXPECT_FALSE(r.privilege_warning_printed);
}

TEST(RealtimeSetup, StackPrefaultTouchesWhatWasAskedWithinTheLimit) {
  EXPECT_EQ(prefault_stack(0), 0U);
  EXPECT_EQ(prefault_stack(128), 128U);
  // Far beyond any stack limit: clamped, not a crash.
  const std::size_t got = prefault_stack(std::size_t{1} << 30);
  EXPECT_LT(got, std::size_t{1} << 30);
}

TEST(RealtimeSetup, BadCpuIsReportedNotApplied) {
  std::FILE* diag = std::tmpfile();
  ASSERT_NE(diag, nullptr);
  RealtimeConfig c = nothing();
  c.cpu = 100000;  // beyond CPU_SETSIZE
  const RealtimeReport r = setup_realtime(c, diag);
  EXPECT_FALSE(r.affinity_set);
  EXPECT_EQ(r.affinity_errno, EINVAL);
  EXPECT_NE(read_all(diag).find("cannot pin to CPU 100000"), std::string::npos);
  std::fclose(diag);
}

}  // namespace
}  // namespace boomrt::platform
