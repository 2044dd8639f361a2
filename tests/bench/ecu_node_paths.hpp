#pragma once
// The schedule of each of the EcuNode tick's paths (docs/runtime.md's map of them):
// the inputs that select it and the tick that takes it. boomrt-callcount counts one
// tick of each; BM_boomrt_ecu_node_tick_worst times the costliest.
#include <cstring>
#include <vector>

#include "ecu_node_path_bench.hpp"

namespace boomrt::bench {

namespace paths_detail {
using Node = EcuNodePathBench::Node;
using namespace ecu::tick_path;

constexpr std::uint64_t kSetPointTick = 300;   // at rest in RUN by then
constexpr std::uint64_t kReplanTick = 1800;    // 1.5 s into the first move
constexpr std::uint64_t kGapTick = 1000;       // positions missing from here ...
constexpr std::uint64_t kGapTicks = 20;        // ... for this many ticks

inline PathTickInput at_rest(std::uint64_t) { return PathTickInput{}; }

// A move at kSetPointTick (3 s), and a second set point mid-move at kReplanTick.
inline PathTickInput moves(std::uint64_t k) {
  PathTickInput in;
  if (k == kSetPointTick) {
    in.set_point = true;
    in.target = {0.5, 0.4, 0.2, 0.3, -0.2};
    in.move_time_s = 3.0;
  } else if (k == kReplanTick) {
    in.set_point = true;
    in.target = {0.1, 0.3, 0.3, 0.1, -0.4};
    in.move_time_s = 2.0;
  }
  return in;
}

// The move above, with the joint positions missing for kGapTicks mid-move.
inline PathTickInput gap_in_move(std::uint64_t k) {
  PathTickInput in = k == kSetPointTick ? moves(k) : PathTickInput{};
  in.positions = k < kGapTick || k >= kGapTick + kGapTicks;
  return in;
}

inline PathTickInput efforts(std::uint64_t k) {
  PathTickInput in;
  in.efforts = k % 10 == 5;  // 100 Hz, between the telemetry slots
  return in;
}

inline PathTickInput tilt_lost(std::uint64_t k) {
  PathTickInput in;
  in.tilt = k < kSetPointTick;
  return in;
}

// From kSetPointTick every joint reads 0.5 rad or m off: rejected as jumps until the
// estimator gives up on them (FAULT).
inline PathTickInput jumped(std::uint64_t k) {
  PathTickInput in;
  in.position_jump_rad_or_m = k < kSetPointTick ? 0.0 : 0.5;
  return in;
}

// A tip move (TipSetPoint, stable mode) at kSetPointTick: 5.5 m from the turntable's
// axis at 0.3 rad, 6.5 m above the ground (the first of the tip-shape benchmark's
// targets), in 4 s. Search, path check, the waypoints, the arrival: about 5 s.
constexpr std::uint64_t kTipTicks = 7000;
inline PathTickInput tip_moves(std::uint64_t k) {
  PathTickInput in;
  if (k == kSetPointTick) {
    in.tip_set_point = true;
    in.tip_target = {-1.2 + 5.5 * 0.955336489125606, 5.5 * 0.29552020666134, -1.05 + 6.5};
    in.tip_move_time_s = 4.0;
  }
  return in;
}

// A unit of the tip move's search (the units up to its steps_total), or of its path
// check (the units after): kTipWork, one request in the run.
inline bool tip_unit(const Node& n, bool search) {
  const auto units = static_cast<int>(n.tip_move().counters().units);
  return (n.paths() & kTipWork) != 0U && (units <= n.tip_move().search().steps_total()) == search;
}

inline bool no_status(const Node& n) { return (n.paths() & (kTelemetry | kStatus)) == 0U; }

inline bool state_is(const Node& n, control::SystemState s) { return n.output().fault.state == s; }
inline bool entered(const Node& n, control::SystemState from, control::SystemState to) {
  return n.output().fault.entered && n.output().fault.previous == from && n.output().fault.state == to;
}
}  // namespace paths_detail

inline const std::vector<PathScenario>& path_scenarios() {
  using namespace paths_detail;
  using control::SystemState;
  static const std::vector<PathScenario> all = {
      {"steady", "RUN at rest, tracking; no telemetry slot", false, at_rest,
       [](const Node& n) { return state_is(n, SystemState::kRun) && n.paths() == 0; }, 150, 400},
      {"moving", "RUN, tracking a move; no telemetry slot", false, moves,
       [](const Node& n) { return state_is(n, SystemState::kRun) && n.paths() == 0 && !n.output().reference.arrived; },
       150, 1000},
      {"telemetry", "the 100 Hz slot: wheel loads, CG wrench, stability, envelope", false, at_rest,
       [](const Node& n) { return n.paths() == kTelemetry; }, 10, 400},
      {"status", "the 10 Hz slot too: heartbeat, status, payload report", false, at_rest,
       [](const Node& n) { return n.paths() == (kTelemetry | kStatus | kPayloadReport); }, 2, 400},
      {"weighing_hold", "hold_until_weighed and no valid estimate: the valves hold", true, at_rest,
       [](const Node& n) { return (n.paths() & kWeighingHold) != 0U && no_status(n); }, 150, 400},
      {"payload_update", "a fresh joint-effort sample: the payload estimator's update", false, efforts,
       [](const Node& n) { return n.paths() == kPayloadUpdate; }, 5, 400},
      {"run_entry", "INIT -> RUN: the ride model seeded (one quasi-static solve)", false, at_rest,
       [](const Node& n) { return entered(n, SystemState::kInit, SystemState::kRun); }, 1, 400},
      {"set_point_at_rest", "a new set point at rest: planned at once (closed form)", false, moves,
       [](const Node& n) { return (n.paths() & kSetPointAtRest) != 0U; }, 1, 400},
      {"replan", "a new set point mid-move: one share of the replan's search", false, moves,
       [](const Node& n) { return (n.paths() & kReplanSearch) != 0U; }, 1, 2000},
      {"hold_entry", "joint positions missing: RUN -> HOLD (status sent at once)", false, gap_in_move,
       [](const Node& n) { return entered(n, SystemState::kRun, SystemState::kHold); }, 1, 1100},
      {"hold", "in HOLD, positions still missing: predicted only", false, gap_in_move,
       [](const Node& n) { return state_is(n, SystemState::kHold) && no_status(n); }, 5, 1100},
      {"reacquired", "positions back after the gap: joints re-seeded", false, gap_in_move,
       [](const Node& n) { return (n.paths() & kReacquired) != 0U; }, 1, 1100},
      {"hold_exit", "HOLD -> RUN: the interrupted move resumed (planned at rest)", false, gap_in_move,
       [](const Node& n) { return entered(n, SystemState::kHold, SystemState::kRun); }, 1, 3000},
      {"tilt_invalid", "the tilt sensor's reading times out: RUN -> HOLD", false, tilt_lost,
       [](const Node& n) { return (n.paths() & kAttitudeInvalid) != 0U && n.output().fault.entered; }, 1, 600},
      {"tilt_invalid_hold", "in HOLD, the tilt sensor still silent", false, tilt_lost,
       [](const Node& n) { return (n.paths() & kAttitudeInvalid) != 0U && state_is(n, SystemState::kHold) && no_status(n); },
       5, 600},
      {"fault_entry", "joint positions rejected as jumps until the estimator is lost: -> FAULT", false, jumped,
       [](const Node& n) { return n.output().fault.entered && state_is(n, SystemState::kFault); }, 1, 600},
      {"fault", "in FAULT (latched until a reset request)", false, jumped,
       [](const Node& n) { return state_is(n, SystemState::kFault) && no_status(n); }, 5, 600},
      {"tip_search", "a tip move's search: one step(1) of the shape search (a tick without costlier paths)",
       false, tip_moves, [](const Node& n) { return tip_unit(n, true); }, 1, kTipTicks},
      {"tip_plan", "a tip move's path check: kSamplesPerUnit points (margin, clearance, tip)", false, tip_moves,
       [](const Node& n) { return tip_unit(n, false); }, 1, kTipTicks},
      {"tip_waypoint", "a tip move's waypoint enters the executive: a set point at rest", false, tip_moves,
       [](const Node& n) { return (n.paths() & kSetPointAtRest) != 0U && n.tip_move().counters().waypoints_issued > 0; },
       1, kTipTicks},
      {"tip_status", "the tip move's state changed: TipStatus sent at once", false, tip_moves, nullptr, 1, kTipTicks,
       [](const EcuNodePathBench& b) { return b.node().tip_move().report().state != b.tip_state_before(); }},
  };
  return all;
}

inline const PathScenario* find_path(const char* name) {
  for (const PathScenario& s : path_scenarios()) {
    if (std::strcmp(s.name, name) == 0) return &s;
  }
  return nullptr;
}

}  // namespace boomrt::bench
