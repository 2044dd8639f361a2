#pragma once
// A capture of the bus in candump's log format (`candump -L`):
//   (1700000001.000000) can0 18FF2080#0102030405060708
// one line per frame, both directions, timestamped by the bus clock (in lockstep the
// simulated clock: t0 = 1 s; over SocketCAN the receive or send time). canplayer
// replays it; python-can, SavvyCAN and cantools read it with config/boomrt.dbc.
// Written under FILE.tmp and renamed by finish().
#include <cstdint>
#include <string>

#include "boomrt/can/frame.hpp"
#include "boomrt/hal/bus_monitor.hpp"
#include "boomrt/sim/atomic_file.hpp"

namespace boomrt::cli {

class CandumpLog final : public hal::BusMonitor {
 public:
  // false when FILE.tmp cannot be created.
  bool open(const std::string& path, const std::string& interface_name);
  void on_wire(const can::Frame& frame) noexcept override;
  // Renames the capture into place; false (no file left) when writing failed.
  bool finish();

  std::uint64_t frames() const { return frames_; }
  const std::string& path() const { return file_.path(); }

 private:
  AtomicFile file_;
  std::string interface_;
  std::uint64_t frames_ = 0;
};

// One candump -L line for `frame` without the newline (exposed for its test).
std::string candump_line(const can::Frame& frame, const std::string& interface_name);

}  // namespace boomrt::cli
