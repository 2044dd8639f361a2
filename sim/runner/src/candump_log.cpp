#include "boomrt/sim/candump_log.hpp"

#include <cinttypes>
#include <cstdio>

namespace boomrt::cli {

namespace {
// SocketCAN's flag bits in the identifier, as candump writes them.
constexpr std::uint32_t kCanErrFlag = 0x20000000U;
}  // namespace

std::string candump_line(const can::Frame& frame, const std::string& interface_name) {
  char buf[96];
  const unsigned long long s = frame.timestamp_us / 1000000U;
  const unsigned long long us = frame.timestamp_us % 1000000U;
  int n = std::snprintf(buf, sizeof buf, "(%llu.%06llu) %s ", s, us, interface_name.c_str());
  std::string line(buf, n > 0 ? static_cast<std::size_t>(n) : 0U);
  // Extended and error frames: 8 hex digits (an error frame's id carries CAN_ERR_FLAG);
  // standard frames: 3.
  if (frame.error()) {
    n = std::snprintf(buf, sizeof buf, "%08" PRIX32 "#", (frame.id & 0x1FFFFFFFU) | kCanErrFlag);
  } else if (frame.extended()) {
    n = std::snprintf(buf, sizeof buf, "%08" PRIX32 "#", frame.id & 0x1FFFFFFFU);
  } else {
    n = std::snprintf(buf, sizeof buf, "%03" PRIX32 "#", frame.id & 0x7FFU);
  }
  line.append(buf, n > 0 ? static_cast<std::size_t>(n) : 0U);
  if (frame.remote()) {
    line += 'R';
    return line;
  }
  const unsigned dlc = frame.dlc <= 8 ? frame.dlc : 8U;
  for (unsigned i = 0; i < dlc; ++i) {
    std::snprintf(buf, sizeof buf, "%02X", static_cast<unsigned>(frame.data[i]));
    line += buf;
  }
  return line;
}

bool CandumpLog::open(const std::string& path, const std::string& interface_name) {
  interface_ = interface_name;
  frames_ = 0;
  return file_.open(path);
}

void CandumpLog::on_wire(const can::Frame& frame) noexcept {
  if (file_.get() == nullptr) return;
  const std::string line = candump_line(frame, interface_);
  std::fputs(line.c_str(), file_.get());
  std::fputc('\n', file_.get());
  ++frames_;
}

bool CandumpLog::finish() { return file_.commit(); }

}  // namespace boomrt::cli
