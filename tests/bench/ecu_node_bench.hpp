#pragma once
// The ECU's whole tick as boomrt-ecu runs it: the joint-position frames of one
// sample in -> EcuNode (decode, CRC-8, alive counter; the executive's tick; encode
// the joint commands and the 100 Hz / 10 Hz telemetry) -> frames out. Shared by
// BM_boomrt_ecu_node_tick and boomrt-callcount's ecu_node_a|b|c.
//
// The frames are encoded up front (a ring of kRingTicks samples), so a run times the
// ECU's side only. kRingTicks is a multiple of the alive counter's 15 values, so the
// counter never jumps when the ring wraps; the ECU sees one fresh sample a tick,
// and every tenth tick the chassis tilt sensor's SSI2 (the set's slope).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "ecu_node_rig.hpp"

namespace boomrt::bench {

class EcuNodeBench {
 public:
  static constexpr int kJoints = EcuNodeRig::kJoints;
  using Node = EcuNodeRig::Node;
  using Positions = can::MessageSet<double, kJoints>::Positions;
  static constexpr std::size_t kRingTicks = 1500;
  static constexpr std::uint64_t kPeriodUs = EcuNodeRig::kPeriodUs;
  static constexpr std::uint64_t kTiltEveryTicks = EcuNodeRig::kTiltEveryTicks;
  static constexpr double kSlope[3] = {0.0, 0.05, -0.08};  // [rad], per set

  // set 0..2: three input sets (poses, amplitudes, rates and slopes, as the
  // executive's tick_a|b|c). Aborts on a broken machine file (a benchmark set-up).
  explicit EcuNodeBench(int set) : rig_("EcuNodeBench", kSlope[set]) {
    const double offset[3][kJoints] = {{0.0, 0.26, 0.0, 0.0, 0.0}, {2.0, 0.8, 0.6, 0.9, -0.5}, {4.5, 1.2, 1.0, 0.4, -1.0}};
    const double amp[3] = {0.01, 0.1, 0.3};
    const double freq[3] = {0.2, 1.0, 2.5};
    ring_.resize(kRingTicks);
    std::uint8_t counter = 0;
    for (std::size_t k = 0; k < kRingTicks; ++k) {
      const double t = 1e-6 * static_cast<double>(k * kPeriodUs);
      can::JointPositions<double, kJoints> sample;
      for (std::size_t i = 0; i < static_cast<std::size_t>(kJoints); ++i) {
        sample.position_rad_or_m[i] = offset[set][i] + amp[set] * std::sin(freq[set] * t + static_cast<double>(i));
      }
      if (can::encode_all<Positions>(sample, counter, rig_.addressing, ring_[k]) != can::EncodeStatus::kOk) std::abort();
      counter = can::next_alive_counter(counter);
    }
  }

  // Tick k (k = 0, 1, ... in order): this period's frames in, one step, frames out.
  void tick(std::uint64_t k) {
    const std::uint64_t now_us = (k + 1) * kPeriodUs;
    for (const can::Frame& f : ring_[static_cast<std::size_t>(k % kRingTicks)]) rig_.node.receive(f, now_us);
    if (k % kTiltEveryTicks == 0) rig_.node.receive(rig_.tilt_frame, now_us);
    rig_.node.step(now_us, 0, rig_.tx);
  }

  const Node& node() const { return rig_.node; }
  const Node::TxFrames& tx() const { return rig_.tx; }

 private:
  EcuNodeRig rig_;
  std::vector<std::array<can::Frame, Positions::kSpec.frames>> ring_;
};

}  // namespace boomrt::bench
