#pragma once
// The ECU's CAN side around the executive, pure (no hal, no OS): frames in ->
// dispatcher (decode, E2E) -> one executive tick -> frames out. platform's
// boomrt-ecu, boomrt-loopbench and the lockstep simulator run exactly this code;
// they differ only in where the frames come from and go to.
//
//   received   JointPositions (boom, 1 kHz)   -> TickInput q_measured / fresh
//              SetPoint (operator, 10 Hz)     -> set point, move time; a sample with
//                                                a new Sequence starts a move; a
//                                                sample with ResetRequest asks for a reset
//              TipSetPoint (operator, 10 Hz)  -> a tip move (tip_move.hpp); a new Sequence
//                                                starts one, a new SetPoint supersedes it
//              JointEfforts (boom, 100 Hz)    -> TickInput effort_measured / efforts_fresh
//                                                (the payload estimator)
//              SSI2 (chassis tilt sensor,     -> TickInput chassis attitude and its
//                    J1939 standard, 100 Hz)     validity (TiltSensorReceiver's checks)
//   sent       JointCommands                    every tick (mode, effort)
//              WheelLoads, CgWrench, Stability,
//              EnvelopeStatus                   100 Hz
//              EcuHeartbeat, ControllerStatus   10 Hz and on every change of state
//              PayloadEstimate                  10 Hz
//              TipStatus                        10 Hz and on every change of the tip move's state
// Telemetry rates run on absolute time (now_us): a due message goes out on the first
// tick at or after its time, the next is due one period later (no burst after a gap).
// Every change of state also goes into a fixed-size TransitionLog (time, tick, from,
// to, cause), which a lost status frame cannot take away.
// No heap; the per-tick work is fixed apart from the paths paths() reports (the
// telemetry slots, set points, state changes: docs/runtime.md maps them and their cost).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "boomrt/can/message_tx.hpp"
#include "boomrt/can/rx_dispatcher.hpp"
#include "boomrt/can/tilt_sensor_receiver.hpp"
#include "boomrt/ecu/actuator_mode_wire.hpp"
#include "boomrt/ecu/executive.hpp"
#include "boomrt/ecu/tick_path.hpp"
#include "boomrt/ecu/tip_move.hpp"
#include "boomrt/ecu/transition_log.hpp"

namespace boomrt::ecu {

struct EcuNodeCounters {
  std::uint32_t ticks = 0;
  std::uint32_t frames_received = 0;     // every frame passed to receive()
  std::uint32_t frames_rejected = 0;     // boomrt frames the E2E checks refused (CRC, DLC,
                                         // repeated / frozen counter, wrong sequence)
  std::uint32_t frames_ignored = 0;      // not boomrt's (see the dispatcher's counters)
  std::uint32_t position_samples = 0;    // ticks with a fresh joint-position sample
  std::uint32_t position_timeouts = 0;   // ticks with the joint positions timed out
  std::uint32_t effort_samples = 0;      // ticks with a fresh joint-effort sample
  std::uint32_t set_points = 0;          // set points with a new sequence passed on
  std::uint32_t reset_requests = 0;      // SetPoint samples carrying a reset request
  std::uint32_t overruns = 0;            // deadline overruns reported by the loop (wraps)
  std::uint32_t frames_sent = 0;         // frames put into TxFrames
  std::uint32_t encode_errors = 0;       // samples refused by the encoder (NaN): not sent
  std::uint32_t unconfigured_ticks = 0;  // steps before a configure() was accepted: nothing sent
  // The chassis tilt sensor (SSI2); per-reason counts in tilt_sensor().counters().
  std::uint32_t tilt_frames = 0;            // SSI2 frames passed to the tilt receiver
  std::uint32_t tilt_frames_accepted = 0;
  std::uint32_t tilt_frames_rejected = 0;   // from the sensor, refused by a check (invalid,
                                            // figure of merit, range, rate)
  std::uint32_t tilt_frames_ignored = 0;    // SSI2 from another source address, or with no
                                            // tilt sensor configured
  std::uint32_t attitude_invalid_ticks = 0; // ticks whose chassis attitude was not usable
  std::uint32_t tip_requests = 0;           // tip set points with a new sequence (and rebalance requests)
  std::uint32_t tip_units_deferred = 0;     // ticks a tip move waited for room (a costlier path ran)
};

// The chassis tilt sensor the node reads. present = false: no sensor, level ground
// is assumed (gravity compensation and the envelope then err on any slope: the unsafe
// choice, for a truck that always works on level, prepared ground).
struct TiltSensorSetup {
  bool present = true;
  can::TiltReceiverConfig receiver{};
};

// Telemetry periods (absolute time, microseconds).
constexpr std::uint64_t kEcuTelemetryPeriodUs = 10000;  // 100 Hz
constexpr std::uint64_t kEcuStatusPeriodUs = 100000;    // 10 Hz

constexpr can::NodeState node_state(control::SystemState s) {
  switch (s) {
    case control::SystemState::kInit: return can::NodeState::kInit;
    case control::SystemState::kRun: return can::NodeState::kOperational;
    case control::SystemState::kHold: return can::NodeState::kDegraded;
    case control::SystemState::kFault: return can::NodeState::kFault;
  }
  return can::NodeState::kFault;
}

constexpr can::ControllerMode controller_mode(control::SystemState s) {
  switch (s) {
    case control::SystemState::kInit: return can::ControllerMode::kInit;
    case control::SystemState::kRun: return can::ControllerMode::kActive;
    case control::SystemState::kHold: return can::ControllerMode::kDegraded;
    case control::SystemState::kFault: return can::ControllerMode::kFault;
  }
  return can::ControllerMode::kFault;
}

// The wire enums carry the control enums' values (docs/can.md lists them).
static_assert(static_cast<int>(can::EnvelopeState::kSlowed) == static_cast<int>(control::EnvelopeReason::kSlowed) &&
                  static_cast<int>(can::EnvelopeState::kRefused) == static_cast<int>(control::EnvelopeReason::kRefused) &&
                  static_cast<int>(can::EnvelopeState::kMarginInvalid) ==
                      static_cast<int>(control::EnvelopeReason::kMarginInvalid) &&
                  static_cast<int>(can::EnvelopeState::kOverload) == static_cast<int>(control::EnvelopeReason::kOverload) &&
                  static_cast<int>(can::EnvelopeState::kPayloadUnknown) ==
                      static_cast<int>(control::EnvelopeReason::kPayloadUnknown),
              "EnvelopeState mirrors control::EnvelopeReason");
static_assert(static_cast<int>(control::FaultCause::kStartupTimeout) == 1 &&
                  static_cast<int>(control::FaultCause::kExternal) == 7 &&
                  static_cast<int>(control::FaultCause::kEffortSaturated) == 9 &&
                  static_cast<int>(control::FaultCause::kAttitudeInvalid) == 10,
              "FaultCode values are documented in docs/can.md and the DBC");
static_assert(static_cast<int>(can::PayloadSourceCode::kConfigured) == static_cast<int>(control::PayloadSource::kConfigured) &&
                  static_cast<int>(can::PayloadSourceCode::kFallback) == static_cast<int>(control::PayloadSource::kFallback) &&
                  static_cast<int>(can::PayloadSourceCode::kEstimate) == static_cast<int>(control::PayloadSource::kEstimate),
              "PayloadSourceCode mirrors control::PayloadSource");
static_assert(static_cast<int>(can::TipEdge::kNone) == static_cast<int>(truck::Edge::kNone),
              "TipEdge mirrors truck::Edge");
static_assert(static_cast<int>(can::TipMode::kRebalance) == static_cast<int>(TipMoveMode::kRebalance) &&
                  static_cast<int>(can::TipState::kRefused) == static_cast<int>(TipMoveState::kRefused) &&
                  static_cast<int>(can::TipRefusal::kOverload) == static_cast<int>(TipMoveRefusal::kOverload) &&
                  static_cast<int>(can::TipRefusal::kCannotHoldTip) == static_cast<int>(TipMoveRefusal::kCannotHoldTip) &&
                  static_cast<int>(can::TipRefusal::kSuperseded) == static_cast<int>(TipMoveRefusal::kSuperseded) &&
                  static_cast<int>(can::TipPath::kAlongFamily) == static_cast<int>(TipMovePath::kAlongFamily),
              "the tip wire enums mirror the tip move's (docs/can.md lists them)");

// ControllerStatus.FaultCode: low byte the fault cause (control::FaultCause, 0 none),
// high byte the envelope's reason (control::EnvelopeReason, 0 clear).
constexpr std::uint16_t fault_code(control::FaultCause cause, control::EnvelopeReason reason) {
  return static_cast<std::uint16_t>(static_cast<unsigned>(cause) | (static_cast<unsigned>(reason) << 8U));
}

template <typename S, int N>
class EcuNode {
 public:
  using Set = can::MessageSet<S, N>;
  static constexpr std::size_t kTransitionLogSize = 32;
  using Transitions = TransitionLog<kTransitionLogSize>;
  static constexpr std::size_t kMaxTxFrames = Set::Commands::kSpec.frames + Set::Wheels::kSpec.frames +
                                              Set::Wrench::kSpec.frames + Set::Stability::kSpec.frames +
                                              Set::Envelope::kSpec.frames + Set::EcuHeartbeat::kSpec.frames +
                                              Set::Status::kSpec.frames + Set::Payload::kSpec.frames +
                                              Set::TipStatus::kSpec.frames;

  struct TxFrames {
    std::array<can::Frame, kMaxTxFrames> frames{};
    std::size_t count = 0;
  };

  // Keeps references to boom and truck: they must outlive the node. Restarts the
  // executive in INIT and the receivers' timeout clocks at now_us.
  ExecutiveConfigError configure(const Model<S, N>& boom, const truck::TruckModel<S>& truck,
                                 const ExecutiveConfig<S, N>& config, const can::CanAddressing& addressing,
                                 std::uint64_t now_us) {
    const ExecutiveConfigError e = executive_.configure(boom, truck, config);
    if (e != ExecutiveConfigError::kOk) return e;
    // Tip moves keep the envelope's warning level; a boom without a tip-space inverse
    // refuses them (kUnsupported) and runs the rest as before.
    truck_ = &truck;
    TipMoveConfig<S> tip = tip_config_;
    tip.shape.warning_margin_m = config.envelope.warning_margin;
    (void)tip_move_.configure(boom, truck, config.stability, tip, config.reference);
    tip_waypoint_pending_ = false;
    addressing_ = addressing;
    dispatcher_.configure(addressing, rx_config_, now_us);
    tilt_.configure(tilt_setup_.receiver, now_us);  // valid: set_tilt_sensor checked it
    const std::uint32_t seq = in_.set_point_seq;  // the executive remembers the last one it saw
    in_ = TickInput<S, N>{};
    in_.set_point_seq = seq;
    start_us_ = now_us;
    next_telemetry_us_ = now_us;
    next_status_us_ = now_us;
    have_set_point_ = false;
    last_sequence_ = 0;
    set_point_refused_ = false;
    have_tip_set_point_ = false;
    last_tip_sequence_ = 0;
    last_tip_state_ = tip_move_.report().state;
    return e;
  }

  // The tip moves' platform angle, clearance and tolerances (applied by the next
  // configure(); the warning margin is always the envelope's).
  void set_tip_move(const TipMoveConfig<S>& c) { tip_config_ = c; }

  // A tip request, as a TipSetPoint with a new sequence makes one (tools and tests
  // call it directly): started on the next step().
  void request_tip(TipMoveMode mode, const Vec3<S>& tip_truck_m, S move_time_s) {
    ++counters_.tip_requests;
    tip_move_.request(mode, tip_truck_m, move_time_s);
  }

  // Receiver timeouts and counter jumps (applied by the next configure()).
  void set_rx_config(const can::RxConfig& c) { rx_config_ = c; }

  // The tilt sensor (applied by the next configure()); false and unchanged when the
  // receiver's configuration is not valid (can::valid(TiltReceiverConfig)).
  bool set_tilt_sensor(const TiltSensorSetup& t) {
    if (!can::valid(t.receiver)) return false;
    tilt_setup_ = t;
    return true;
  }

  // One received frame: SSI2 goes to the tilt receiver, everything else is decoded
  // and E2E-checked by the dispatcher; the value waits for the next step().
  void receive(const can::Frame& frame, std::uint64_t now_us) {
    ++counters_.frames_received;
    if (frame.extended() && !frame.remote() && !frame.error() && can::parse_id(frame.id).pgn == can::kSsi2Pgn) {
      receive_tilt(frame, now_us);
      return;
    }
    const can::DispatchResult r = dispatcher_.dispatch(frame, now_us);
    const bool ours = r.kind != can::MessageKind::kNone;
    counters_.frames_ignored += static_cast<std::uint32_t>(!ours);
    counters_.frames_rejected += static_cast<std::uint32_t>(ours && !can::usable(r.e2e));
  }

  void step(std::uint64_t now_us, std::uint32_t overruns_since_last, TxFrames& tx) {
    ++counters_.ticks;
    tx.count = 0;
    paths_ = 0;
    in_.now_us = now_us;

    // Joint positions: the last complete sample, fresh when it arrived since the last tick.
    const can::E2EStatus pos = dispatcher_.joint_positions().poll(now_us);
    const bool fresh = pos == can::E2EStatus::kOk;
    const auto& q = dispatcher_.joint_positions().value().position_rad_or_m;
    for (int i = 0; i < N; ++i) in_.q_measured[i] = q[static_cast<std::size_t>(i)];
    in_.fresh = fresh ? control::all_joints<N>() : control::JointMask{0};
    counters_.position_samples += static_cast<std::uint32_t>(fresh);
    counters_.position_timeouts += static_cast<std::uint32_t>(pos == can::E2EStatus::kTimeout);

    // Joint efforts (the payload estimator's input): fresh when a sample arrived since the last tick.
    in_.efforts_fresh = dispatcher_.joint_efforts().poll(now_us) == can::E2EStatus::kOk;
    const auto& tau = dispatcher_.joint_efforts().value().effort_Nm_or_N;
    for (int i = 0; i < N; ++i) in_.effort_measured[i] = tau[static_cast<std::size_t>(i)];
    counters_.effort_samples += static_cast<std::uint32_t>(in_.efforts_fresh);

    // Set point: a new Sequence (or the first sample) starts a move.
    const bool sp_fresh = dispatcher_.set_point().poll(now_us) == can::E2EStatus::kOk;
    const can::SetPoint<S, N>& sp = dispatcher_.set_point().value();
    const bool new_set_point = sp_fresh && (!have_set_point_ || sp.sequence != last_sequence_);
    if (new_set_point) {
      have_set_point_ = true;
      last_sequence_ = sp.sequence;
      ++in_.set_point_seq;
      for (int i = 0; i < N; ++i) in_.set_point[i] = sp.position_rad_or_m[static_cast<std::size_t>(i)];
      in_.move_time_s = sp.move_time_s;
      ++counters_.set_points;
      tip_move_.supersede();  // the operator's joint set point takes over
      tip_waypoint_pending_ = false;
    }
    // Tip set point: a new Sequence (or the first sample) starts a tip move; a joint
    // set point of the same tick takes over from it (below).
    const bool tip_fresh = dispatcher_.tip_set_point().poll(now_us) == can::E2EStatus::kOk;
    const can::TipSetPoint<S>& tsp = dispatcher_.tip_set_point().value();
    if (tip_fresh && (!have_tip_set_point_ || tsp.sequence != last_tip_sequence_)) {
      have_tip_set_point_ = true;
      last_tip_sequence_ = tsp.sequence;
      request_tip(static_cast<TipMoveMode>(tsp.mode),
                  Vec3<S>(tsp.tip_truck_m[0], tsp.tip_truck_m[1], tsp.tip_truck_m[2]), tsp.move_time_s);
      if (new_set_point) tip_move_.supersede();
    }
    // A tip move's next waypoint, decided last tick, goes in as a set point.
    const bool waypoint = tip_waypoint_pending_;
    if (waypoint) {
      ++in_.set_point_seq;
      in_.set_point = tip_waypoint_;
      in_.move_time_s = tip_waypoint_time_s_;
      tip_waypoint_pending_ = false;
    }
    in_.reset_request = sp_fresh && sp.reset_request;
    counters_.reset_requests += static_cast<std::uint32_t>(in_.reset_request);
    // Chassis attitude: SAE J670 on the wire (pitch nose up), ISO 8855 here (nose down).
    const can::TiltReading tilt = tilt_.poll(now_us);
    in_.attitude_measured = tilt_setup_.present;
    in_.attitude_valid = (tilt.status == can::TiltStatus::kOk) | !tilt_setup_.present;
    in_.chassis_roll_rad = S(tilt.roll_rad);
    in_.chassis_pitch_rad = S(-tilt.pitch_rad);
    counters_.attitude_invalid_ticks += static_cast<std::uint32_t>(tilt_setup_.present & !in_.attitude_valid);
    in_.overrun = overruns_since_last > 0;
    in_.skipped_ticks = overruns_since_last;
    counters_.overruns += overruns_since_last;

    const std::uint32_t refused_before = out_.counters.set_points_refused;
    const std::uint32_t overload_before = out_.counters.overload_refused_set_points;
    if (executive_.step(in_, out_) == ExecutiveStatus::kNotConfigured) {
      // No configuration, no addressing: send nothing (the boom's command timeout holds it).
      ++counters_.unconfigured_ticks;
      return;
    }
    if (out_.fault.entered) {
      transitions_.record({now_us, counters_.ticks, out_.fault.previous, out_.fault.state, out_.fault.cause});
    }
    // A set point in motion may be refused ticks later, when its replan is decided.
    const bool refused = out_.counters.set_points_refused != refused_before;
    set_point_refused_ = new_set_point ? refused : (set_point_refused_ || refused);

    // Every tick: the joint commands.
    commands_.mode = to_wire(out_.mode);
    for (int i = 0; i < N; ++i) commands_.effort_Nm_or_N[static_cast<std::size_t>(i)] = out_.command.effort[i];
    send(commands_tx_, commands_, tx);

    const bool telemetry_due = due(now_us, next_telemetry_us_, kEcuTelemetryPeriodUs);
    if (telemetry_due) send_telemetry(tx);
    // Heartbeat and status at 10 Hz, and at once on every change of state, so a
    // listener times the ECU's reactions to the tick, not to the 100 ms slot.
    const bool status_due = due(now_us, next_status_us_, kEcuStatusPeriodUs);
    if (status_due || out_.fault.entered) send_status(now_us, tx);
    if (status_due) send_payload(tx);
    paths_ = out_.paths | (telemetry_due ? tick_path::kTelemetry : TickPaths{0}) |
             (status_due || out_.fault.entered ? tick_path::kStatus : TickPaths{0}) |
             (status_due ? tick_path::kPayloadReport : TickPaths{0});

    // The tip move, last: one unit of its work only on a tick that took none of the
    // costlier paths, so no tick costs more than the bound (docs/runtime.md).
    constexpr TickPaths kCostly = tick_path::kSetPointAtRest | tick_path::kReplanSearch | tick_path::kTransition |
                                  tick_path::kTruckSeeded | tick_path::kPayloadUpdate | tick_path::kOverloadCheck |
                                  tick_path::kTelemetry | tick_path::kStatus | tick_path::kPayloadReport;
    TipMoveTick<S, N> t;
    t.believed_boom = &executive_.believed_model();
    t.q_estimate = out_.estimate.q;
    t.qd_estimate = out_.estimate.qd;
    t.q_target = executive_.reference_target();
    t.reference_arrived = out_.reference.arrived;
    t.state = out_.fault.state;
    t.gravity_slope_truck_mps2 = truck::gravity_in_truck(truck_->gravity_mps2, out_.slope_roll_rad, out_.slope_pitch_rad);
    t.gravity_attitude_truck_mps2 =
        truck::gravity_in_truck(truck_->gravity_mps2, out_.attitude_roll_rad, out_.attitude_pitch_rad);
    t.waypoint_refused = waypoint && out_.counters.set_points_refused != refused_before;
    t.waypoint_overload = waypoint && out_.counters.overload_refused_set_points != overload_before;
    t.may_work = (paths_ & kCostly) == 0U;
    const std::uint32_t units_before = tip_move_.counters().units;
    const bool working = tip_move_.active() && (tip_move_.report().state != TipMoveState::kMoving);
    counters_.tip_units_deferred += static_cast<std::uint32_t>(working && !t.may_work);
    tip_waypoint_pending_ = tip_move_.step(t, tip_waypoint_, tip_waypoint_time_s_);
    paths_ |= tip_move_.counters().units != units_before ? tick_path::kTipWork : TickPaths{0};
    // Its status at 10 Hz and on every change of its state (a refusal or the arrival
    // reaches the operator at once); after the tip step, so it tells this tick's state.
    const bool tip_changed = tip_move_.report().state != last_tip_state_;
    last_tip_state_ = tip_move_.report().state;
    if (status_due || tip_changed) send_tip_status(tx);
  }

  // The paths the last step() took (tick_path.hpp): the executive's and the telemetry's.
  TickPaths paths() const { return paths_; }

  const TickInput<S, N>& input() const { return in_; }
  const TickOutput<S, N>& output() const { return out_; }
  const EcuNodeCounters& counters() const { return counters_; }
  const can::RxDispatcher<S, N>& dispatcher() const { return dispatcher_; }
  const Executive<S, N>& executive() const { return executive_; }
  const can::CanAddressing& addressing() const { return addressing_; }
  const Transitions& transitions() const { return transitions_; }
  const can::TiltSensorReceiver& tilt_sensor() const { return tilt_; }
  const TipMove<S, N>& tip_move() const { return tip_move_; }
  const TiltSensorSetup& tilt_setup() const { return tilt_setup_; }

 private:
  void receive_tilt(const can::Frame& frame, std::uint64_t now_us) {
    ++counters_.tilt_frames;
    if (!tilt_setup_.present) {
      ++counters_.tilt_frames_ignored;
      return;
    }
    const can::TiltFrameResult r = tilt_.on_frame(frame, now_us);
    counters_.tilt_frames_accepted += static_cast<std::uint32_t>(r == can::TiltFrameResult::kAccepted);
    counters_.tilt_frames_ignored += static_cast<std::uint32_t>(r == can::TiltFrameResult::kIgnored);
    counters_.tilt_frames_rejected +=
        static_cast<std::uint32_t>(r != can::TiltFrameResult::kAccepted && r != can::TiltFrameResult::kIgnored);
  }

  static bool due(std::uint64_t now_us, std::uint64_t& next_us, std::uint64_t period_us) {
    if (now_us < next_us) return false;
    next_us += period_us;
    if (next_us <= now_us) next_us = now_us + period_us;  // after a gap: resume, no burst
    return true;
  }

  // A margin for the wire: a non-finite one is sent as the most negative value
  // (outside the polygon), so the frame still goes out when it matters most.
  static S wire_margin(S m) { return std::isfinite(m) ? m : S(-3.2768); }

  template <class M>
  void send(can::MessageTx<M>& txm, const typename M::Value& v, TxFrames& tx) {
    std::array<can::Frame, M::kSpec.frames> f{};
    const can::EncodeStatus st = txm.encode(v, addressing_, f);
    const bool ok = (st == can::EncodeStatus::kOk || st == can::EncodeStatus::kSaturated) &&
                    tx.count + f.size() <= kMaxTxFrames;
    if (!ok) {
      ++counters_.encode_errors;
      return;
    }
    for (const can::Frame& x : f) tx.frames[tx.count++] = x;
    counters_.frames_sent += static_cast<std::uint32_t>(f.size());
  }

  void send_telemetry(TxFrames& tx) {
    can::WheelLoads<S> w;
    for (std::size_t c = 0; c < truck::kCorners; ++c) {
      w.load_N[c] = out_.wheel_loads.load_N[c];
      w.lifted[c] = out_.wheel_loads.lifted[c];
    }
    send(wheels_tx_, w, tx);

    can::CgWrench<S> cg;
    for (int i = 0; i < 3; ++i) {
      cg.force_N[static_cast<std::size_t>(i)] = out_.cg_wrench.force_N[i];
      cg.moment_Nm[static_cast<std::size_t>(i)] = out_.cg_wrench.moment_Nm[i];
    }
    send(wrench_tx_, cg, tx);

    can::StabilityMeasures<S> st;
    st.min_load_ratio = out_.stability.min_load_ratio;
    st.cop_margin_m = out_.stability.cop_margin_m;
    st.force_angle_rad = out_.stability.force_angle_rad;
    st.critical_edge = static_cast<can::TipEdge>(out_.stability.critical_edge);
    st.tip_over = out_.stability.tip_over_imminent;
    send(stability_tx_, st, tx);

    can::EnvelopeStatus<S> es;
    es.reason = static_cast<can::EnvelopeState>(out_.envelope.reason);
    es.set_point_refused = set_point_refused_;
    es.set_point_sequence = last_sequence_;
    es.velocity_scale = out_.envelope.velocity_scale;
    es.margin_m = wire_margin(out_.margin);
    es.margin_predicted_m = wire_margin(out_.margin_predicted);
    send(envelope_tx_, es, tx);
  }

  void send_payload(TxFrames& tx) {
    can::PayloadEstimate<S> p;
    p.valid = out_.payload_estimate.valid;
    p.overload = out_.payload.overload;
    p.source = static_cast<can::PayloadSourceCode>(out_.payload.source);
    p.mass_kg = out_.payload_estimate.mass_kg;
    p.mass_sigma_kg = out_.payload_estimate.mass_sigma_kg;
    p.believed_mass_kg = out_.payload.payload.mass_kg;
    send(payload_tx_, p, tx);
  }

  void send_tip_status(TxFrames& tx) {
    const TipMoveReport<S, N>& r = tip_move_.report();
    can::TipStatus<S> ts;
    ts.sequence = last_tip_sequence_;
    ts.mode = static_cast<can::TipMode>(r.mode);
    ts.state = static_cast<can::TipState>(r.state);
    ts.refusal = static_cast<can::TipRefusal>(r.refusal);
    ts.path = static_cast<can::TipPath>(r.path);
    ts.path_meets_warning = r.path_meets_warning;
    ts.segments_left = static_cast<std::uint8_t>(r.segments_left > 15 ? 15 : r.segments_left);
    ts.min_load_ratio = r.min_load_ratio;
    ts.naive_min_load_ratio = r.naive_min_load_ratio;
    ts.cop_margin_m = wire_margin(r.cop_margin_m);
    ts.path_min_margin_m = wire_margin(r.path_min_margin_m);
    send(tip_status_tx_, ts, tx);
  }

  void send_status(std::uint64_t now_us, TxFrames& tx) {
    can::Heartbeat hb;
    hb.state = node_state(out_.fault.state);
    hb.uptime_ms = static_cast<std::uint32_t>((now_us - start_us_) / 1000U);
    send(heartbeat_tx_, hb, tx);

    can::ControllerStatus cs;
    cs.mode = controller_mode(out_.fault.state);
    cs.fault_code = fault_code(out_.fault.cause, out_.envelope.reason);
    cs.overrun_count = counters_.overruns;
    send(status_tx_, cs, tx);
  }

  Executive<S, N> executive_{};
  can::RxDispatcher<S, N> dispatcher_{};
  can::RxConfig rx_config_{};
  can::TiltSensorReceiver tilt_{};
  TiltSensorSetup tilt_setup_{};
  can::CanAddressing addressing_{};
  TickInput<S, N> in_{};
  TickOutput<S, N> out_{};
  can::JointCommands<S, N> commands_{};
  can::MessageTx<typename Set::Commands> commands_tx_{};
  can::MessageTx<typename Set::Wheels> wheels_tx_{};
  can::MessageTx<typename Set::Wrench> wrench_tx_{};
  can::MessageTx<typename Set::Stability> stability_tx_{};
  can::MessageTx<typename Set::Envelope> envelope_tx_{};
  can::MessageTx<typename Set::EcuHeartbeat> heartbeat_tx_{};
  can::MessageTx<typename Set::Status> status_tx_{};
  can::MessageTx<typename Set::Payload> payload_tx_{};
  can::MessageTx<typename Set::TipStatus> tip_status_tx_{};
  std::uint64_t start_us_ = 0;
  std::uint64_t next_telemetry_us_ = 0;
  std::uint64_t next_status_us_ = 0;
  std::uint8_t last_sequence_ = 0;
  bool have_set_point_ = false;
  bool set_point_refused_ = false;
  TickPaths paths_ = 0;
  EcuNodeCounters counters_{};
  const truck::TruckModel<S>* truck_ = nullptr;
  TipMoveConfig<S> tip_config_{};
  TipMove<S, N> tip_move_{};
  VecN<S, N> tip_waypoint_ = VecN<S, N>::Zero();
  S tip_waypoint_time_s_ = S(0);
  bool tip_waypoint_pending_ = false;
  bool have_tip_set_point_ = false;
  std::uint8_t last_tip_sequence_ = 0;
  TipMoveState last_tip_state_ = TipMoveState::kIdle;
  Transitions transitions_{};
};

// The ECU node for the shipped booms: the default 5-joint boom in double and float, the
// paper's 4-joint boom in double. src/ecu defines them (EXTERN empty); every other user
// links that code, so the no-heap symbol check on the core archive reads what runs.
#define BOOMRT_ECU_NODE_INSTANTIATION(EXTERN, S, N) EXTERN template class EcuNode<S, N>;
#define BOOMRT_SHIPPED_ECU_NODES(EXTERN) BOOMRT_FOR_EACH_SHIPPED_BOOM(BOOMRT_ECU_NODE_INSTANTIATION, EXTERN)

BOOMRT_SHIPPED_ECU_NODES(extern)

}  // namespace boomrt::ecu
