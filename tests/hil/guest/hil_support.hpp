#pragma once
// Support for the HIL test program that runs inside the QEMU guest (or on a host
// whose kernel has vcan): a result table, a raw CAN_RAW peer that plays the other
// nodes (and the misbehaving ones), interface up/down, a TX qdisc that drops, and
// spawning can-utils.
#include <linux/can.h>
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "boomrt/can/frame.hpp"

namespace boomrt::hil {

// One case's checks: every failed check is kept with its message.
class Report {
 public:
  bool check(bool ok, const std::string& what);
  void note(const std::string& info) { notes_.push_back(info); }
  void skip(const std::string& reason) { skipped_ = reason; }
  bool skipped() const { return !skipped_.empty(); }
  const std::string& skip_reason() const { return skipped_; }
  bool passed() const { return failures_.empty(); }
  const std::vector<std::string>& failures() const { return failures_; }
  const std::vector<std::string>& notes() const { return notes_; }
  int checks() const { return checks_; }

 private:
  std::vector<std::string> failures_;
  std::vector<std::string> notes_;
  std::string skipped_;
  int checks_ = 0;
};

std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));

// A plain CAN_RAW socket with no filters: sends anything, including frames the
// HAL must reject (wrong DLC, RTR, error frames, bad CRC).
class RawPeer {
 public:
  explicit RawPeer(const char* ifname, bool receive_all = false);
  ~RawPeer();
  RawPeer(const RawPeer&) = delete;
  RawPeer& operator=(const RawPeer&) = delete;
  bool ok() const { return fd_ >= 0; }
  bool send_raw(const can_frame& cf);
  bool send(const can::Frame& f);
  // Error frame with the given class bits (and data[1] detail).
  bool send_error(std::uint32_t classes, std::uint8_t detail1 = 0);
  // Frames received since the last call (non-blocking drain).
  int drain(std::vector<can_frame>* out = nullptr);

 private:
  int fd_ = -1;
};

bool set_link(const char* ifname, bool up);
// Root pfifo qdisc of `limit` packets on ifname (limit 0: every packet dropped ->
// ENOBUFS), or removes the root qdisc. Uses rtnetlink directly (no tc in the guest).
bool add_pfifo_root(const char* ifname, std::uint32_t limit);
bool del_root_qdisc(const char* ifname);
bool set_txqueuelen(const char* ifname, int len);

// Starts argv[0] (found on PATH) with stdout to out_path (or /dev/null); returns pid or -1.
pid_t spawn(const std::vector<std::string>& argv, const char* out_path = nullptr);
bool stop(pid_t pid, int signal_number);  // signals and reaps
bool wait_exit(pid_t pid, int timeout_ms);  // true if it exited by itself in time
// Exit code of pid, or -1 when it did not exit normally within timeout_ms (then killed).
int wait_status(pid_t pid, int timeout_ms);

void sleep_us(std::uint64_t us);
std::uint64_t mono_us();

}  // namespace boomrt::hil
