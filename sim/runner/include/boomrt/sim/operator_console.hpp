#pragma once
// The operator at the console: sends the scenario's set points as SetPoint frames
// (joint targets) or TipSetPoint frames (a bucket-tip target, a rebalance). A set
// point whose time has come waits until the ECU reports it is running (as an operator
// waits for the console's ready light): the ECU refuses moves in INIT, HOLD and FAULT.
// The console repeats its present request at 10 Hz; a new one goes out at once with a
// new sequence and replaces the other stream (one request is active at a time).
#include <algorithm>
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
  using Set = can::MessageSet<double, N>;
  static constexpr std::size_t kMaxFrames = std::max<std::size_t>(Set::SetPoint::kSpec.frames,
                                                                  Set::TipSetPoint::kSpec.frames);

  // What the console did at one step.
  struct Output {
    std::optional<Vec> started;              // a joint set point out for the first time: its target
    std::optional<std::size_t> tip_started;  // a tip or rebalance entry out for the first time: its index
    std::array<can::Frame, kMaxFrames> frames{};
    std::size_t count = 0;                   // frames to send now
  };

  // `set_points` (the scenario's, in time order) outlive the console.
  void configure(const std::vector<ScenarioSetPoint>& set_points, const can::CanAddressing& addressing);
  // The console at now_us (t_s into the run); true with `out.frames` filled when a
  // request is to be sent now.
  bool step(std::uint64_t now_us, double t_s, bool ecu_running, Output& out);

  std::uint64_t set_points_sent() const { return sent_; }          // SetPoint samples
  std::uint64_t tip_set_points_sent() const { return tip_sent_; }  // TipSetPoint samples
  // The sequence of the last TipSetPoint request (0 before the first).
  std::uint8_t tip_sequence() const { return tip_.sequence; }

 private:
  enum class Sending : std::uint8_t { kNothing, kSetPoint, kTipSetPoint };
  void start(const ScenarioSetPoint& p, std::size_t index, Output& out);

  const std::vector<ScenarioSetPoint>* set_points_ = nullptr;
  can::CanAddressing addressing_{};
  std::size_t next_ = 0;
  std::size_t pending_ = 0;
  bool have_pending_ = false;
  std::uint8_t counter_ = 0;
  std::uint8_t tip_counter_ = 0;
  std::uint64_t last_sent_us_ = 0;
  Sending sending_ = Sending::kNothing;
  can::SetPoint<double, N> set_point_{};
  can::TipSetPoint<double> tip_{};
  std::uint64_t sent_ = 0;
  std::uint64_t tip_sent_ = 0;
};

extern template class OperatorConsole<4>;
extern template class OperatorConsole<5>;

}  // namespace boomrt::cli
