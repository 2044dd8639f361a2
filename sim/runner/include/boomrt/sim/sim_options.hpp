#pragma once
// How `boomrt sim` runs a scenario: where the files go, lockstep or real time, the
// control law and rate, the integrator, the ECU's timing and the bus capture.
#include <cstdint>
#include <optional>
#include <string>

#include "boomrt/ecu/executive.hpp"

namespace boomrt::cli {

// Lockstep with the ECU as a loop of its own (the conditions of a plant and an ECU
// that free-run at one rate as two programs): each ECU release comes phase_us after
// the plant's period starts, wakes up a seeded uniform [0, jitter_us] later, and is
// skipped with probability skip_rate (an overrun: the next tick reports it). A tick
// that wakes after the plant's next period has begun reads two samples and the next
// none, as in the HIL guest.
struct EcuTiming {
  double phase_us = 0;
  double jitter_us = 0;
  double skip_rate = 0;
  std::uint64_t seed = 1;
  double frame_gap_us = 0;  // the boom node's frames leave this far apart (0: at once)
};

struct SimOptions {
  std::string out_dir;
  std::string can_interface;       // empty: lockstep over the in-process bus
  ecu::ControllerKind controller = ecu::ControllerKind::kPdGravity;
  double rate_hz = 1000;
  double duration_s = 0;           // 0: the scenario's
  bool plots = true;
  bool dormand_prince = false;     // the adaptive accuracy integrator instead of fixed steps
  bool progress = true;
  std::optional<EcuTiming> ecu_timing;  // empty: the ECU ticks with the plant's period
  std::string candump_path;        // non-empty: capture the bus there (candump -L format)
};

}  // namespace boomrt::cli
