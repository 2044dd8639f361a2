#pragma once
// The operator at the console: sends the scenario's set points as SetPoint frames.
// A set point whose time has come waits until the ECU reports it is running (as an
// operator waits for the console's ready light): the ECU refuses moves in INIT, HOLD
// and FAULT. The console repeats its set point at 10 Hz; a new one goes out at once.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "boomrt/can/message_set.hpp"
#include "boomrt/sim/scenario.hpp"

namespace boomrt::cli {

template <int N>
class OperatorConsole {
 public:
  using Vec = VecN<double, N>;
  using Frames = std::array<can::Frame, can::MessageSet<double, N>::SetPoint::kSpec.frames>;

  // `set_points` (the scenario's, in time order) outlive the console.
  void configure(const std::vector<ScenarioSetPoint>& set_points, const can::CanAddressing& addressing);
  // The console at now_us (t_s into the run). `started` gets the target of a set
  // point that goes out for the first time now; true with `frames` filled when the
  // set point is to be sent now.
  bool step(std::uint64_t now_us, double t_s, bool ecu_running, std::optional<Vec>& started, Frames& frames);

  std::uint64_t set_points_sent() const { return sent_; }

 private:
  const std::vector<ScenarioSetPoint>* set_points_ = nullptr;
  can::CanAddressing addressing_{};
  std::size_t next_ = 0;
  std::size_t pending_ = 0;
  bool have_pending_ = false;
  std::uint8_t counter_ = 0;
  std::uint64_t last_sent_us_ = 0;
  bool sending_ = false;
  can::SetPoint<double, N> set_point_{};
  std::uint64_t sent_ = 0;
};

extern template class OperatorConsole<4>;
extern template class OperatorConsole<5>;

}  // namespace boomrt::cli
