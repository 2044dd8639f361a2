#pragma once
// What a simulation run writes as it goes: run.csv (one row per control period:
// the plant's truth, the command, the ECU's telemetry and, in lockstep, its
// reference and estimates) and, with --candump, the capture of the bus. Both are
// written under NAME.tmp and renamed when the run ends.
#include <cstdint>
#include <string>
#include <vector>

#include "boomrt/hal/bus_monitor.hpp"
#include "boomrt/sim/candump_log.hpp"
#include "boomrt/sim/closed_loop.hpp"
#include "boomrt/sim/run_log.hpp"

namespace boomrt::cli {

template <int N>
class RunRecorder {
 public:
  // Opens the capture (options' candump_path, when set) and run.csv in the options'
  // out_dir; false with `error` naming the file.
  bool open(const ClosedLoop<N>& loop, std::string& error);
  // What the loop's bus is to show every frame to (nullptr without --candump).
  hal::BusMonitor* capture() { return capturing_ ? &candump_ : nullptr; }
  // The row for t_s: the loop's state, the actuators' command for [t_s, t_s + dt] and
  // the bucket tip the joints reach (loop.reached_tip_m()).
  void row(double t_s, const sim::ActuatorCommand<N>& cmd, const ClosedLoop<N>& loop, const Vec3<double>& tip_m);
  // Renames run.csv into place; false when writing failed.
  bool finish_csv() { return log_.finish(); }
  // Renames the capture into place (true without one); the loop must no longer show it frames.
  bool finish_capture();

  const std::string& csv_path() const { return log_.path(); }
  const std::vector<std::string>& csv_header() const { return log_.header(); }
  std::size_t csv_rows() const { return log_.rows(); }
  const std::string& capture_path() const { return candump_.path(); }
  std::uint64_t captured_frames() const { return candump_.frames(); }

 private:
  void add_columns(const LoadedMachine<N>& machine);

  RunLog log_{};
  CandumpLog candump_;
  bool capturing_ = false;
  struct Columns {
    int t = 0, q = 0, qd = 0, q_ref = 0, q_est = 0, qd_est = 0, effort_cmd = 0, effort = 0, mount = 0, cg = 0, loads = 0, lifted = 0;
    int min_load_ratio = 0, cop_margin = 0, force_angle = 0, tip_over = 0, mode = 0, ecu_mode = 0, fault_code = 0;
    int envelope_scale = 0, envelope_reason = 0, ecu_margin = 0, ecu_margin_predicted = 0;
    int applied_force_angle = 0, applied_tip_over = 0;
    int payload_true = 0, payload_estimate = 0, payload_believed = 0;
    int attitude_true = 0, attitude_est = 0;  // roll, pitch each
    int tip = 0, tip_state = 0, tip_refusal = 0, tip_path = 0;  // tip x, y, z; TipStatus
  } col_{};
};

extern template class RunRecorder<4>;
extern template class RunRecorder<5>;

}  // namespace boomrt::cli
