#pragma once
// The HIL cases: each runs against vcan0 and fills a Report.
#include "hil_support.hpp"

namespace boomrt::hil {

constexpr const char* kIf = "vcan0";

struct Case {
  const char* name;
  void (*run)(Report&);
};

// Backend level (hil_backend_cases.cpp).
void case_roundtrip_ids_filters_timestamps(Report& r);
void case_newest_per_id(Report& r);
void case_foreign_flood(Report& r);
void case_wrong_dlc(Report& r);
void case_remote_frame(Report& r);
void case_error_frames(Report& r);
void case_link_down_up(Report& r);
void case_reopen_backoff_absolute_time(Report& r);
void case_interface_removed_and_recreated(Report& r);
void case_rx_queue_overflow_counted(Report& r);
void case_enobufs_full_tx_queue(Report& r);
void case_bad_interface_names(Report& r);
void case_call_cost_profile(Report& r);
// Codec / E2E level (hil_e2e_cases.cpp).
void case_e2e_bad_crc(Report& r);
void case_e2e_repeated_and_skipped_counters(Report& r);
void case_e2e_timeout(Report& r);
void case_candump_log_decoded(Report& r);
// The HAL's GoogleTest unit tests, on this kernel (hil_main.cpp).
void case_hal_unit_tests_in_guest(Report& r);

}  // namespace boomrt::hil
