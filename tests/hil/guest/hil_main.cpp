// boomrt-hil: the hardware-in-the-loop cases against vcan0, run in the QEMU guest
// (or on a host with vcan). Prints a per-case table and one machine-readable line:
//   BOOMRT_HIL_RESULT pass=<n> fail=<n> total=<n>
// Exit code 0 only when every case passed.  usage: boomrt-hil [case-substring]
#include <cstdio>
#include <cstring>

#include "hil_cases.hpp"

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
      {"e2e_bad_crc", case_e2e_bad_crc},
      {"e2e_repeated_skipped_counters", case_e2e_repeated_and_skipped_counters},
      {"e2e_timeout", case_e2e_timeout},
      {"candump_log_decoded", case_candump_log_decoded},
  };
  const char* only = argc > 1 ? argv[1] : nullptr;
  int pass = 0;
  int fail = 0;
  std::printf("BOOMRT_HIL %-34s %-6s %6s  %s\n", "case", "result", "checks", "detail");
  for (const Case& c : cases) {
    if (only != nullptr && std::strstr(c.name, only) == nullptr) continue;
    Report r;
    const std::uint64_t t0 = mono_us();
    c.run(r);
    const double ms = static_cast<double>(mono_us() - t0) / 1000.0;
    r.passed() ? ++pass : ++fail;
    std::printf("BOOMRT_HIL %-34s %-6s %6d  %.0f ms\n", c.name, r.passed() ? "PASS" : "FAIL", r.checks(), ms);
    for (const auto& n : r.notes()) std::printf("BOOMRT_HIL   note: %s\n", n.c_str());
    for (const auto& f : r.failures()) std::printf("BOOMRT_HIL   FAILED: %s\n", f.c_str());
    std::fflush(stdout);
  }
  std::printf("BOOMRT_HIL_RESULT pass=%d fail=%d total=%d\n", pass, fail, pass + fail);
  std::fflush(stdout);
  return fail == 0 && pass > 0 ? 0 : 1;
}
