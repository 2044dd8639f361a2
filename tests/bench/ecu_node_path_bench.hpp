#pragma once
// The EcuNode driven through each of its tick's paths, for boomrt-callcount's path_*
// entries and BM_boomrt_ecu_node_tick_worst: the default 5-joint boom on a perfect
// plant (the joint positions fed back are the last tick's reference, the efforts
// its command), with a schedule of set points and input faults. Each path is one
// Scenario: what the operator and the sensors send on tick k, and which tick of the
// run takes the path (found by a first, unmeasured run: the runs are deterministic).
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ecu_node_rig.hpp"

namespace boomrt::bench {

// What the bus carries on one tick.
struct PathTickInput {
  bool positions = true;   // the joint-position sample (false: a missing sample)
  double position_jump_rad_or_m = 0;  // added to every joint's position (a sensor fault)
  bool efforts = false;    // a joint-effort sample (the payload estimator's input)
  bool tilt = true;        // the tilt sensor's SSI2, if due (every 10 ticks)
  bool set_point = false;  // a new set point (new sequence) to `target` in `move_time_s`
  std::array<double, 5> target{};
  double move_time_s = 0;
  bool tip_set_point = false;  // a new TipSetPoint (new sequence) to `tip_target` in `tip_move_time_s`
  std::array<double, 3> tip_target{};  // truck axes [m]
  double tip_move_time_s = 0;
  can::TipMode tip_mode = can::TipMode::kStable;
};

class EcuNodePathBench {
 public:
  static constexpr int kJoints = EcuNodeRig::kJoints;
  using Node = EcuNodeRig::Node;
  using Set = can::MessageSet<double, kJoints>;
  static constexpr std::uint64_t kPeriodUs = EcuNodeRig::kPeriodUs;
  static constexpr std::uint64_t kTiltEveryTicks = EcuNodeRig::kTiltEveryTicks;
  static constexpr std::size_t kMaxFrames = Set::Positions::kSpec.frames + Set::Efforts::kSpec.frames +
                                            Set::SetPoint::kSpec.frames + Set::TipSetPoint::kSpec.frames + 1;

  // hold_until_weighed false: RUN tracks at once (the weighing hold is its own path).
  explicit EcuNodePathBench(bool hold_until_weighed) : rig_("EcuNodePathBench", 0.0, hold_until_weighed) {
    for (int i = 0; i < kJoints; ++i) pose_[static_cast<std::size_t>(i)] = kStartPose[i];
  }

  // The frames of tick k: encoded here, outside what a measurement counts.
  void prepare(std::uint64_t k, const PathTickInput& in) {
    count_ = 0;
    tip_state_before_ = rig_.node.tip_move().report().state;
    if (in.positions) {
      can::JointPositions<double, kJoints> p;
      p.position_rad_or_m = pose_;
      for (double& x : p.position_rad_or_m) x += in.position_jump_rad_or_m;
      std::array<can::Frame, Set::Positions::kSpec.frames> f{};
      if (can::encode_all<Set::Positions>(p, positions_counter_, rig_.addressing, f) != can::EncodeStatus::kOk) std::abort();
      positions_counter_ = can::next_alive_counter(positions_counter_);
      for (const can::Frame& x : f) frames_[count_++] = x;
    }
    if (in.efforts) {
      can::JointEfforts<double, kJoints> e;
      for (int i = 0; i < kJoints; ++i) e.effort_Nm_or_N[static_cast<std::size_t>(i)] = rig_.node.output().command.effort[i];
      std::array<can::Frame, Set::Efforts::kSpec.frames> f{};
      if (can::encode_all<Set::Efforts>(e, efforts_counter_, rig_.addressing, f) != can::EncodeStatus::kOk) std::abort();
      efforts_counter_ = can::next_alive_counter(efforts_counter_);
      for (const can::Frame& x : f) frames_[count_++] = x;
    }
    if (in.set_point) {
      can::SetPoint<double, kJoints> sp;
      sp.position_rad_or_m = in.target;
      sp.move_time_s = in.move_time_s;
      sp.sequence = ++sequence_;
      std::array<can::Frame, Set::SetPoint::kSpec.frames> f{};
      if (can::encode_all<Set::SetPoint>(sp, set_point_counter_, rig_.addressing, f) != can::EncodeStatus::kOk) std::abort();
      set_point_counter_ = can::next_alive_counter(set_point_counter_);
      for (const can::Frame& x : f) frames_[count_++] = x;
    }
    if (in.tip_set_point) {
      can::TipSetPoint<double> tsp;
      tsp.tip_truck_m = in.tip_target;
      tsp.move_time_s = in.tip_move_time_s;
      tsp.mode = in.tip_mode;
      tsp.sequence = ++tip_sequence_;
      std::array<can::Frame, Set::TipSetPoint::kSpec.frames> f{};
      if (can::encode_all<Set::TipSetPoint>(tsp, tip_counter_, rig_.addressing, f) != can::EncodeStatus::kOk) std::abort();
      tip_counter_ = can::next_alive_counter(tip_counter_);
      for (const can::Frame& x : f) frames_[count_++] = x;
    }
    if (in.tilt && k % kTiltEveryTicks == 0) frames_[count_++] = rig_.tilt_frame;
  }

  // Tick k: the prepared frames in, one step, frames out; then the perfect plant
  // follows the reference.
  void tick(std::uint64_t k) {
    const std::uint64_t now_us = (k + 1) * kPeriodUs;
    for (std::size_t i = 0; i < count_; ++i) rig_.node.receive(frames_[i], now_us);
    rig_.node.step(now_us, 0, rig_.tx);
  }
  void follow_reference() {
    if (rig_.node.output().fault.state != control::SystemState::kRun) return;
    for (int i = 0; i < kJoints; ++i) pose_[static_cast<std::size_t>(i)] = rig_.node.output().reference.q[i];
  }

  const Node& node() const { return rig_.node; }
  const Node::TxFrames& tx() const { return rig_.tx; }
  // The tip move's state before the last tick (TipStatus goes out on a change of it;
  // read by prepare(), outside what a measurement counts).
  ecu::TipMoveState tip_state_before() const { return tip_state_before_; }

  static constexpr double kStartPose[kJoints] = {0.0, 0.26, 0.0, 0.0, 0.0};

 private:
  EcuNodeRig rig_;
  std::array<can::Frame, kMaxFrames> frames_{};
  std::size_t count_ = 0;
  std::array<double, kJoints> pose_{};
  std::uint8_t positions_counter_ = 0;
  std::uint8_t efforts_counter_ = 0;
  std::uint8_t set_point_counter_ = 0;
  std::uint8_t sequence_ = 0;
  std::uint8_t tip_counter_ = 0;
  std::uint8_t tip_sequence_ = 0;
  ecu::TipMoveState tip_state_before_ = ecu::TipMoveState::kIdle;
};

// One path: the schedule, the machine's weighing setting, and the tick that takes the
// path (the occurrence-th tick after which `taken` holds; `taken_by_bench`, when set,
// instead of `taken`, for a path that needs more than the node after the tick).
struct PathScenario {
  const char* name;
  const char* what;  // what selects the path
  bool hold_until_weighed;
  std::function<PathTickInput(std::uint64_t k)> schedule;
  std::function<bool(const EcuNodePathBench::Node&)> taken;
  int occurrence;
  std::uint64_t ticks;  // the run's length
  std::function<bool(const EcuNodePathBench&)> taken_by_bench = nullptr;
};

inline bool path_taken(const PathScenario& s, const EcuNodePathBench& b) {
  return s.taken_by_bench ? s.taken_by_bench(b) : s.taken(b.node());
}

// Every tick of a scenario's run that takes its path, in order (a first, unmeasured run).
inline std::vector<std::uint64_t> ticks_taking_path(const PathScenario& s) {
  std::vector<std::uint64_t> ticks;
  EcuNodePathBench probe(s.hold_until_weighed);
  for (std::uint64_t k = 0; k < s.ticks; ++k) {
    probe.prepare(k, s.schedule(k));
    probe.tick(k);
    probe.follow_reference();
    if (path_taken(s, probe)) ticks.push_back(k);
  }
  return ticks;
}

// Runs a scenario with every tick that takes its path through `measured` (callgrind's
// --dump-after on it writes one profile a tick: the costliest is the path's worst),
// the others through `plain`. Returns those ticks.
inline std::vector<std::uint64_t> run_path_each(const PathScenario& s, void (*measured)(EcuNodePathBench&, std::uint64_t)) {
  const std::vector<std::uint64_t> chosen = ticks_taking_path(s);
  EcuNodePathBench bench(s.hold_until_weighed);
  std::size_t next = 0;
  const std::uint64_t end = chosen.empty() ? 0 : chosen.back() + 1;
  for (std::uint64_t k = 0; k < end; ++k) {
    bench.prepare(k, s.schedule(k));
    if (next < chosen.size() && chosen[next] == k) {
      measured(bench, k);
      ++next;
    } else {
      bench.tick(k);
    }
    bench.follow_reference();
  }
  return chosen;
}

// Runs a scenario: the ticks before the chosen one through `plain`, the chosen one
// through `measured` (for callgrind's --toggle-collect), the rest through `plain`.
// Returns the chosen tick, or -1 when the path was never taken.
inline long run_path(const PathScenario& s, void (*measured)(EcuNodePathBench&, std::uint64_t), bool stop_after) {
  long chosen = -1;
  {
    EcuNodePathBench probe(s.hold_until_weighed);
    int seen = 0;
    for (std::uint64_t k = 0; k < s.ticks && chosen < 0; ++k) {
      probe.prepare(k, s.schedule(k));
      probe.tick(k);
      probe.follow_reference();
      if (path_taken(s, probe) && ++seen == s.occurrence) chosen = static_cast<long>(k);
    }
  }
  if (chosen < 0 || measured == nullptr) return chosen;
  EcuNodePathBench bench(s.hold_until_weighed);
  for (std::uint64_t k = 0; k < s.ticks; ++k) {
    bench.prepare(k, s.schedule(k));
    if (static_cast<long>(k) == chosen) {
      measured(bench, k);
      if (stop_after) break;
    } else {
      bench.tick(k);
    }
    bench.follow_reference();
  }
  return chosen;
}

// A bench that has run the scenario up to the tick that takes the path, with that
// tick's frames prepared: tick(chosen) runs it (on a copy, as often as wanted: the
// copies share the original's boom and truck models). nullptr if never taken.
inline std::unique_ptr<EcuNodePathBench> bench_before_path(const PathScenario& s, std::uint64_t& chosen) {
  const long at = run_path(s, nullptr, true);
  if (at < 0) return nullptr;
  chosen = static_cast<std::uint64_t>(at);
  auto bench = std::make_unique<EcuNodePathBench>(s.hold_until_weighed);
  for (std::uint64_t k = 0; k < chosen; ++k) {
    bench->prepare(k, s.schedule(k));
    bench->tick(k);
    bench->follow_reference();
  }
  bench->prepare(chosen, s.schedule(chosen));
  return bench;
}

}  // namespace boomrt::bench
