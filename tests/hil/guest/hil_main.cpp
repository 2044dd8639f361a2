// boomrt-hil: the hardware-in-the-loop cases against vcan0, run in the QEMU guest
// (or on a host with vcan). Prints a per-case table and one machine-readable line:
//   BOOMRT_HIL_RESULT pass=<n> fail=<n> total=<n>
// Exit code 0 only when every case passed.  usage: boomrt-hil [case-substring]
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>

#include "hil_cases.hpp"

namespace boomrt::hil {
void case_hal_unit_tests_in_guest(Report& r) {
  const char* exe = "/hil/boomrt-hal-unit";
  if (access(exe, X_OK) != 0) {
    r.skip("no /hil/boomrt-hal-unit (built only when the target's GoogleTest is installed)");
    return;
  }
  const char* log = "/tmp/boomrt-hal-unit.log";
  const pid_t pid = spawn({exe, "--gtest_brief=1"}, log);
  const int rc = pid > 0 ? wait_status(pid, 120000) : -1;
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("[  PASSED  ]", 0) == 0 || line.rfind("[  FAILED  ]", 0) == 0) r.note(line);
  }
  r.check(rc == 0, fmt("GoogleTest exit code %d", rc));
}
}  // namespace boomrt::hil

int main(int argc, char** argv) {
  using namespace boomrt::hil;
  const Case cases[] = {
      {"roundtrip_ids_filters_timestamps", case_roundtrip_ids_filters_timestamps},
      {"newest_per_id", case_newest_per_id},
      {"foreign_flood", case_foreign_flood},
      {"wrong_dlc", case_wrong_dlc},
      {"remote_frame", case_remote_frame},
      {"error_frames_busoff_controller", case_error_frames},
      {"link_down_up_reopen", case_link_down_up},
      {"reopen_backoff_absolute_time", case_reopen_backoff_absolute_time},
      {"interface_removed_recreated", case_interface_removed_and_recreated},
      {"rx_queue_overflow_counted", case_rx_queue_overflow_counted},
      {"enobufs_full_tx_queue", case_enobufs_full_tx_queue},
      {"bad_interface_names", case_bad_interface_names},
      {"call_cost_profile", case_call_cost_profile},
      {"e2e_bad_crc", case_e2e_bad_crc},
      {"e2e_repeated_skipped_counters", case_e2e_repeated_and_skipped_counters},
      {"e2e_timeout", case_e2e_timeout},
      {"candump_log_decoded", case_candump_log_decoded},
      {"hal_unit_tests_in_guest", case_hal_unit_tests_in_guest},
  };
  const char* only = argc > 1 ? argv[1] : nullptr;
  int pass = 0;
  int fail = 0;
  int skip = 0;
  std::printf("BOOMRT_HIL %-34s %-6s %6s  %s\n", "case", "result", "checks", "detail");
  for (const Case& c : cases) {
    if (only != nullptr && std::strstr(c.name, only) == nullptr) continue;
    Report r;
    const std::uint64_t t0 = mono_us();
    c.run(r);
    const double ms = static_cast<double>(mono_us() - t0) / 1000.0;
    const char* verdict = r.skipped() && r.passed() ? "SKIP" : r.passed() ? "PASS" : "FAIL";
    (r.skipped() && r.passed()) ? ++skip : r.passed() ? ++pass : ++fail;
    std::printf("BOOMRT_HIL %-34s %-6s %6d  %.0f ms\n", c.name, verdict, r.checks(), ms);
    if (r.skipped()) std::printf("BOOMRT_HIL   skipped: %s\n", r.skip_reason().c_str());
    for (const auto& n : r.notes()) std::printf("BOOMRT_HIL   note: %s\n", n.c_str());
    for (const auto& f : r.failures()) std::printf("BOOMRT_HIL   FAILED: %s\n", f.c_str());
    std::fflush(stdout);
  }
  std::printf("BOOMRT_HIL_RESULT pass=%d fail=%d skip=%d total=%d\n", pass, fail, skip, pass + fail + skip);
  std::fflush(stdout);
  return fail == 0 && pass > 0 ? 0 : 1;
}
