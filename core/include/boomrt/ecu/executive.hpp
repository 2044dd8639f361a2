#pragma once
// One tick of the boom ECU, pure: explicit dt, no OS calls, no heap, a fixed
// sequence of fixed-size steps (ros2_control's update(), PX4's module core):
//
//   joint measurements -> estimator (q, qd, qdd) -> fault state machine
//   -> RNE for the boom's mount and CG wrench on the truck's slope
//   -> 7-DOF truck step (dynamic wheel loads) and its stability measures
//   -> envelope protection (quasi-static margin now and at the operator's
//      predicted pose) -> reference generator, slowed by the envelope
//   -> control law for the state (none / track / hold / safe) -> saturation
//   -> joint commands and telemetry.
//
// The I/O around it (CAN frames in and out, the periodic timer) lives outside
// the executive: see ecu/ecu_node.hpp (frames in and out, pure) and platform/.
#include <array>
#include <cstddef>
#include <cstdint>

#include "boomrt/control/actuator_mode.hpp"
#include "boomrt/control/control.hpp"
#include "boomrt/control/default_gains.hpp"
#include "boomrt/control/effort_saturation.hpp"
#include "boomrt/control/envelope_protection.hpp"
#include "boomrt/control/fault_monitor.hpp"
#include "boomrt/control/joint_control.hpp"
#include "boomrt/control/joint_estimator.hpp"
#include "boomrt/control/joint_mask.hpp"
#include "boomrt/control/payload_belief.hpp"
#include "boomrt/control/payload_estimator.hpp"
#include "boomrt/control/payload_sample_filter.hpp"
#include "boomrt/control/reference_generator.hpp"
#include "boomrt/ecu/tick_path.hpp"
#include "boomrt/control/supervision.hpp"
#include "boomrt/dynamics/boom.hpp"
#include "boomrt/dynamics/model_payload.hpp"
#include "boomrt/truck/truck.hpp"
#include "boomrt/truck/boom_load_cases.hpp"

namespace boomrt::ecu {

enum class ControllerKind : std::uint8_t { kPd, kPdGravity, kComputedTorque };

inline const char* to_string(ControllerKind k) {
  switch (k) {
    case ControllerKind::kPd: return "pd";
    case ControllerKind::kPdGravity: return "pd-gravity";
    case ControllerKind::kComputedTorque: return "computed-torque";
  }
  return "?";
}

// The inverse of to_string(ControllerKind): false (and `out` untouched) for any
// other name.
inline bool controller_kind_from(const char* name, ControllerKind& out) {
  const ControllerKind kinds[] = {ControllerKind::kPd, ControllerKind::kPdGravity, ControllerKind::kComputedTorque};
  for (const ControllerKind k : kinds) {
    const char* a = to_string(k);
    const char* b = name;
    while (*a != '\0' && *a == *b) {
      ++a;
      ++b;
    }
    if (*a == '\0' && *b == '\0') {
      out = k;
      return true;
    }
  }
  return false;
}

template <typename S, int N>
struct ExecutiveConfig {
  S dt_s = S(0.001);
  ControllerKind controller = ControllerKind::kPdGravity;
  control::PdGains<S, N> pd{};
  control::ComputedTorqueGains<S, N> computed_torque =
      control::ComputedTorqueGains<S, N>::critically_damped(S(control::kDefaultComputedTorqueWn));
  VecN<S, N> effort_max = VecN<S, N>::Constant(S(2.0e5));  // [N m] or [N]
  control::EstimatorConfig<S, N> estimator{};
  control::ReferenceLimits<S, N> reference{};
  control::EnvelopeConfig<S> envelope{};  // margins: centre of pressure inside the wheel polygon [m]
  control::FaultConfig fault{};
  control::SupervisionConfig<S, N> supervision{};  // tracking and saturation bounds
  control::PayloadBeliefConfig<S> payload{};       // estimation on/off, rated capacity, overload
  control::PayloadEstimatorConfig<S, N> payload_estimator{};  // per effort sample
  S payload_filter_tau_s = S(0.05);   // low-pass of the estimator's inputs (payload_sample_filter.hpp)
  S payload_sample_s = S(0.01);       // the effort samples' period (JointEfforts: 10 ms)
  truck::StabilityThresholds<S> stability{};
  S envelope_lookahead_s = S(0.5);  // how far ahead the operator's motion is predicted
  // Whether the sprung body leans on its suspension (false: a rigid base, outriggers
  // down). Without a measured attitude (TickInput::attitude_measured): gravity
  // compensation along the slope plus the lean the ride model estimates (true) or the
  // slope (false); the envelope always counts the lean (the safe side). With one,
  // gravity compensation and the envelope take the measurement (it has the real lean),
  // and the ride model the slope under it: measured - model lean (true) or measured.
  bool compensate_truck_lean = true;
};

// The reference's rate limits for a joint type when none are stated: 0.5 rad/s and
// 1 rad/s^2 (0.2 m/s and 0.4 m/s^2 for prismatic joints).
template <typename S>
constexpr S default_qd_max(JointType t) {
  return t == JointType::kPrismatic ? S(0.2) : S(0.5);
}
template <typename S>
constexpr S default_qdd_max(JointType t) {
  return t == JointType::kPrismatic ? S(0.4) : S(1);
}

// The joints' end stops of `boom` into the estimator and the reference.
template <typename S, int N>
void apply_joint_limits(const Model<S, N>& boom, ExecutiveConfig<S, N>& c) {
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    c.estimator.q_min[i] = boom.q_min[k];
    c.estimator.q_max[i] = boom.q_max[k];
    c.reference.q_min[i] = boom.q_min[k];
    c.reference.q_max[i] = boom.q_max[k];
  }
}

// A configuration for `boom` with the given PD gains: reference limits from the
// joint limits, with the joint type's default rate limits; everything else at its default.
template <typename S, int N, std::size_t M>
ExecutiveConfig<S, N> executive_config_for(const Model<S, N>& boom, const std::array<S, M>& kp,
                                           const std::array<S, M>& kd) {
  static_assert(M == static_cast<std::size_t>(N), "one gain per joint");
  ExecutiveConfig<S, N> c;
  apply_joint_limits(boom, c);
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    c.pd.kp[i] = kp[k];
    c.pd.kd[i] = kd[k];
    c.reference.qd_max[i] = default_qd_max<S>(boom.type[k]);
    c.reference.qdd_max[i] = default_qdd_max<S>(boom.type[k]);
  }
  return c;
}

enum class ExecutiveConfigError : std::uint8_t {
  kOk,
  kBadDt,
  kEstimator,
  kReference,
  kEnvelope,
  kFault,
  kEffortLimit,
  kLookahead,
  kInputMaxAge,  // fault.input_max_age_ticks > estimator.reacquire_after_missed
  kSupervision,
  kPayload,
};

inline const char* to_string(ExecutiveConfigError e) {
  switch (e) {
    case ExecutiveConfigError::kOk: return "ok";
    case ExecutiveConfigError::kBadDt: return "dt must be finite and positive";
    case ExecutiveConfigError::kEstimator: return "estimator configuration refused";
    case ExecutiveConfigError::kReference: return "reference limits refused";
    case ExecutiveConfigError::kEnvelope: return "envelope thresholds refused";
    case ExecutiveConfigError::kFault: return "fault state machine configuration refused";
    case ExecutiveConfigError::kEffortLimit: return "effort limits must be finite and positive";
    case ExecutiveConfigError::kLookahead: return "envelope lookahead must be finite and not negative";
    case ExecutiveConfigError::kInputMaxAge:
      return "fault input_max_age_ticks must not exceed estimator reacquire_after_missed";
    case ExecutiveConfigError::kSupervision: return "supervision bounds refused";
    case ExecutiveConfigError::kPayload: return "payload estimator or rated capacity refused";
  }
  return "?";
}

// What one step() did. kNotConfigured: configure() was never called or refused its
// last configuration; the output is the safe one (mode kDisabled, zero efforts).
enum class ExecutiveStatus : std::uint8_t { kOk, kNotConfigured };

inline const char* to_string(ExecutiveStatus s) {
  switch (s) {
    case ExecutiveStatus::kOk: return "ok";
    case ExecutiveStatus::kNotConfigured: return "not configured";
  }
  return "?";
}

template <typename S, int N>
struct TickInput {
  std::uint64_t now_us = 0;                // absolute time of this tick
  VecN<S, N> q_measured = VecN<S, N>::Zero();
  control::JointMask fresh = 0;            // joints with a fresh, E2E-accepted sample
  std::uint32_t set_point_seq = 0;         // a new value starts a move to set_point
  VecN<S, N> set_point = VecN<S, N>::Zero();
  S move_time_s = S(0);
  bool reset_request = false;              // clear a latched FAULT (needs valid input)
  bool overrun = false;                    // the previous tick missed its deadline
  std::uint32_t skipped_ticks = 0;         // releases the loop skipped since the previous tick
  VecN<S, N> effort_measured = VecN<S, N>::Zero();  // joint efforts the boom measures [N m] or [N]
  bool efforts_fresh = false;              // effort_measured is a new, E2E-accepted sample
  S slope_roll_rad = S(0);                 // ground slope from level (ISO 8855), used when
  S slope_pitch_rad = S(0);                // no attitude is measured (0: level ground assumed)
  // The chassis attitude from level (ISO 8855) as a chassis-mounted tilt sensor
  // measures it: the ground's slope plus the sprung body's lean on its suspension.
  // When attitude_measured, it replaces slope_*: gravity compensation and the envelope
  // take it as it is, the ride model the slope under it (attitude - the ride model's
  // lean), so the lean is counted once. attitude_valid false is an input fault.
  bool attitude_measured = false;
  bool attitude_valid = true;
  S chassis_roll_rad = S(0);
  S chassis_pitch_rad = S(0);
};

struct ExecutiveCounters {
  std::uint32_t ticks = 0;
  std::uint32_t set_points_accepted = 0;
  std::uint32_t set_points_refused = 0;
  std::uint32_t moves_resumed = 0;        // moves a HOLD interrupted, resumed on the way back to RUN
  std::uint32_t non_finite_commands = 0;
  std::uint32_t envelope_limited_ticks = 0;
  std::uint32_t truck_rejected_steps = 0;
  std::uint32_t overload_ticks = 0;       // ticks with the believed payload over the rated capacity
  std::uint32_t overload_refused_set_points = 0;  // margin-reducing set points refused while overloaded
};

template <typename S, int N>
struct TickOutput {
  control::EffortCommand<S, N> command{};     // to the actuators (effort after saturation)
  control::ActuatorMode mode = control::ActuatorMode::kDisabled;
  control::FaultOutput fault{};
  control::EstimatorReport estimator{};
  control::JointState<S, N> estimate{};
  control::ReferenceSample<S, N> reference{};
  control::EnvelopeOutput<S, N> envelope{};
  Wrench<S> mount_wrench{};
  Wrench<S> cg_wrench{};
  truck::WheelLoads<S> wheel_loads{};
  truck::Stability<S> stability{};
  S margin = S(0);                // centre-of-pressure margin in the wheel polygon, boom held at its pose [m]
  S margin_predicted = S(0);      // the same at the operator's predicted pose [m]
  // The ground's slope under the truck this tick (a measured attitude less the ride
  // model's lean, or the configured slope) and the chassis attitude the envelope took
  // (the measurement, or the slope plus that lean) [rad, ISO 8855].
  S slope_roll_rad = S(0);
  S slope_pitch_rad = S(0);
  S attitude_roll_rad = S(0);
  S attitude_pitch_rad = S(0);
  control::PayloadReport<S> payload_estimate{};  // the estimator's latest report
  control::PayloadBelief<S> payload{};           // what the models use this tick
  ExecutiveCounters counters{};
  TickPaths paths = 0;  // the paths this tick took (tick_path.hpp)
};

template <typename S, int N>
class Executive {
 public:
  // Keeps references to boom and truck: they must outlive the executive.
  ExecutiveConfigError configure(const Model<S, N>& boom, const truck::TruckModel<S>& truck,
                                 const ExecutiveConfig<S, N>& config) {
    // A refused configuration leaves the executive unconfigured, not half-configured.
    boom_ = nullptr;
    truck_ = nullptr;
    if (!(config.dt_s > S(0)) || !std::isfinite(config.dt_s)) return ExecutiveConfigError::kBadDt;
    for (int i = 0; i < N; ++i) {
      if (!(config.effort_max[i] > S(0)) || !std::isfinite(config.effort_max[i])) {
        return ExecutiveConfigError::kEffortLimit;
      }
    }
    if (!(config.envelope_lookahead_s >= S(0)) || !std::isfinite(config.envelope_lookahead_s)) {
      return ExecutiveConfigError::kLookahead;
    }
    if (estimator_.configure(config.estimator) != control::EstimatorConfigError::kOk) {
      return ExecutiveConfigError::kEstimator;
    }
    if (reference_.configure(config.reference) != control::ReferenceConfigError::kOk) {
      return ExecutiveConfigError::kReference;
    }
    if (envelope_.configure(config.envelope) != control::EnvelopeConfigError::kOk) {
      return ExecutiveConfigError::kEnvelope;
    }
    if (fault_.configure(config.fault) != control::FaultConfigError::kOk) return ExecutiveConfigError::kFault;
    if (supervisor_.configure(config.supervision, config.dt_s) != control::SupervisionConfigError::kOk) {
      return ExecutiveConfigError::kSupervision;
    }
    // The estimator's count of ticks without a sample stops at reacquire_after_missed:
    // an age limit beyond it would never call the input stale.
    if (config.fault.input_max_age_ticks > config.estimator.reacquire_after_missed) {
      return ExecutiveConfigError::kInputMaxAge;
    }
    if (payload_estimator_.configure(config.payload_estimator) != control::PayloadConfigError::kOk ||
        payload_belief_.configure(config.payload, boom.payload) != control::PayloadBeliefConfigError::kOk ||
        !payload_filter_.configure(config.payload_filter_tau_s, config.dt_s, config.payload_sample_s)) {
      return ExecutiveConfigError::kPayload;
    }
    // The models the executive computes with: the boom with the payload it believes.
    model_ = boom;
    unloaded_last_ = unloaded_last_body(boom);
    boom_ = &boom;
    truck_ = &truck;
    config_ = config;
    restart();
    return ExecutiveConfigError::kOk;
  }

  // Back to INIT with the truck at rest under no boom (counters kept).
  void restart() {
    estimator_.reset();
    fault_.restart();
    reference_.reset(VecN<S, N>::Zero());
    truck_data_ = truck::TruckData<S>{};
    seed_truck_ = true;
    pending_fault_ = control::FaultCause::kNone;
    last_mode_ = control::ActuatorMode::kDisabled;
    resume_pending_ = false;
    supervisor_.reset();
    last_reference_q_.setZero();
    payload_filter_.reset();
    last_saturated_ = 0;
    was_running_ = false;
    payload_estimator_.reset();
    payload_belief_.reset();
    set_payload(model_, unloaded_last_, payload_belief_.belief().payload);
  }

  [[nodiscard]] ExecutiveStatus step(const TickInput<S, N>& in, TickOutput<S, N>& out) {
    if (boom_ == nullptr || truck_ == nullptr) {
      out = TickOutput<S, N>{};
      out.counters = counters_;
      return ExecutiveStatus::kNotConfigured;
    }
    Model<S, N>& boom = model_;  // with the believed payload (set below)
    const truck::TruckModel<S>& truck = *truck_;
    const S dt = config_.dt_s;
    ++counters_.ticks;

    // 1. Joint state.
    // Joints held by their valves over the last period (the previous tick's command
    // was not kEffort) are predicted at rest.
    const control::JointMask held =
        last_mode_ == control::ActuatorMode::kEffort ? control::JointMask{0} : control::all_joints<N>();
    const std::uint32_t reacquired_before = estimator_.counters().reacquired;
    out.estimator = estimator_.step(in.q_measured, in.fresh, dt, in.skipped_ticks, held);
    TickPaths paths = 0;
    paths |= in.fresh == control::all_joints<N>() ? TickPaths{0} : tick_path::kSamplesMissing;
    paths |= estimator_.counters().reacquired != reacquired_before ? tick_path::kReacquired : TickPaths{0};
    out.estimate = estimator_.state();
    const control::JointState<S, N>& x = out.estimate;

    // 1b. Payload: each fresh effort sample updates the estimate (gravity along the
    //     truck's attitude with the ride model's lean of the last tick); the models
    //     take the payload believed from it (payload_belief.hpp), every tick.
    //     The estimator sees the joint state and the efforts through the same
    //     low-pass (payload_sample_filter.hpp says why).
    payload_filter_.tick(x.q, x.qd, x.qdd);
    if (in.efforts_fresh) payload_filter_.sample();
    if (in.efforts_fresh && payload_filter_.ready()) {
      BaseMotion<S> pbase;
      // Along the attitude gravity compensation takes: a rigid base (no lean
      // modelled) weighs along the slope, as the boom on it is loaded.
      const bool lean = config_.compensate_truck_lean | in.attitude_measured;
      pbase.gravity_mps2 = gravity_in_frame0(boom.gravity_mps2, lean ? chassis_roll(in) : in.slope_roll_rad,
                                             lean ? chassis_pitch(in) : in.slope_pitch_rad, boom.mount_yaw_rad);
      payload_estimator_.update(boom, data_, payload_filter_.q(), payload_filter_.qd(), payload_filter_.qdd(),
                                in.effort_measured, pbase);
      paths |= tick_path::kPayloadUpdate;
    }
    out.payload_estimate = payload_estimator_.report();
    out.payload = payload_belief_.update(out.payload_estimate);
    set_payload(boom, unloaded_last_, out.payload.payload);
    counters_.overload_ticks += static_cast<std::uint32_t>(out.payload.overload);

    // 2. Fault state machine.
    control::FaultInput fin;
    // Valid: every joint has an accepted sample younger than input_max_age_ticks.
    // (| and &, not || and &&: no branch, the same instructions every tick.)
    fin.input_valid = (out.estimator.status == control::EstimatorStatus::kOk) |
                      ((out.estimator.status == control::EstimatorStatus::kPredicted) &
                       (out.estimator.oldest_sample_ticks < config_.fault.input_max_age_ticks));
    fin.attitude_valid = !in.attitude_measured | in.attitude_valid;
    fin.overrun = in.overrun;
    fin.reset_request = in.reset_request;
    fin.external_fault = out.estimator.status == control::EstimatorStatus::kLost ? control::FaultCause::kEstimatorLost
                                                                                : pending_fault_;
    pending_fault_ = control::FaultCause::kNone;
    // Supervision of the last tick's tracking: its reference against this estimate, its
    // command's saturation.
    fin.supervision = supervisor_.step(last_reference_q_, x.q, last_saturated_, was_running_);
    out.fault = fault_.step(fin);
    const bool run = out.fault.state == control::SystemState::kRun;
    paths |= run ? TickPaths{0} : tick_path::kNotRunning;
    paths |= fin.attitude_valid ? TickPaths{0} : tick_path::kAttitudeInvalid;
    if (out.fault.entered) {
      paths |= tick_path::kTransition;
      // A move that HOLD interrupted is remembered; FAULT and INIT forget it.
      const bool from_run = out.fault.previous == control::SystemState::kRun;
      if (from_run && out.fault.state == control::SystemState::kHold) {
        // A replan still searched is the operator's latest set point: that one resumes.
        const bool planning = reference_.planning();
        resume_pending_ = planning || !reference_.current().arrived;
        resume_target_ = planning ? reference_.pending_target() : reference_.target();
        resume_remaining_s_ =
            planning ? reference_.pending_duration_s() : reference_.duration_s() - reference_.elapsed_s();
      } else if (out.fault.state != control::SystemState::kRun) {
        resume_pending_ = false;
      }
      // Every (re)entry starts the reference from where the boom is: no jump. Back in
      // RUN after a HOLD the interrupted move goes on to its set point from there, in
      // the time it had left (or longer, as the limits need): the operator's set
      // point still stands, and is only repeated, not re-sent.
      reference_.reset(x.q);
      if (run && out.fault.previous == control::SystemState::kHold && resume_pending_) {
        // From rest (the reset above): planned at once.
        const bool ok = reference_.command(resume_target_, resume_remaining_s_) == control::ReferenceStatus::kOk;
        ok ? ++counters_.moves_resumed : ++counters_.set_points_refused;
        paths |= tick_path::kSetPointAtRest;
      }
      resume_pending_ = resume_pending_ && !run;
    }

    // 3. New set point (only while running; refused ones are counted).
    //    Overloaded, a set point whose held margin is below the held margin now is
    //    refused (a rated-capacity limiter: the operator may only bring the load in).
    if (in.set_point_seq != last_set_point_seq_) {
      last_set_point_seq_ = in.set_point_seq;
      bool ok = run;
      if (ok && out.payload.overload) {
        paths |= tick_path::kOverloadCheck;
        const Vec3<S> g_now = truck::gravity_in_truck(truck.gravity_mps2, chassis_roll(in), chassis_pitch(in));
        const S m_now = truck::applied_cop_margin(truck, truck::held_boom_cg_wrench(boom, data_, x.q, g_now), g_now);
        const S m_target =
            truck::applied_cop_margin(truck, truck::held_boom_cg_wrench(boom, data_, in.set_point, g_now), g_now);
        ok = m_target >= m_now;
        counters_.overload_refused_set_points += static_cast<std::uint32_t>(!ok);
      }
      ok = ok && reference_.command(in.set_point, in.move_time_s) == control::ReferenceStatus::kOk;
      // In motion the replan is searched over the next ticks: counted when decided (step 7).
      const bool planning = ok && reference_.planning();
      if (!planning) ok ? ++counters_.set_points_accepted : ++counters_.set_points_refused;
      paths |= ok && !planning ? tick_path::kSetPointAtRest : TickPaths{0};
    }

    // 4. The boom's wrench on the truck on its slope, from the estimated motion.
    //    A measured chassis attitude holds the lean already: the slope under it is the
    //    measurement less the lean the ride model has (its state before this tick's
    //    step), or the measurement itself on a truck that does not lean
    //    (compensate_truck_lean false: a rigid base, outriggers down).
    const bool measured = in.attitude_measured;
    const S slope_roll = measured ? in.chassis_roll_rad - model_lean_roll() : in.slope_roll_rad;
    const S slope_pitch = measured ? in.chassis_pitch_rad - model_lean_pitch() : in.slope_pitch_rad;
    BaseMotion<S> base;
    base.gravity_mps2 = gravity_in_frame0(boom.gravity_mps2, slope_roll, slope_pitch, boom.mount_yaw_rad);
    const Vec3<S> g_truck = truck::gravity_in_truck(truck.gravity_mps2, slope_roll, slope_pitch);
    rnea(boom, data_, x.q, x.qd, x.qdd, base);
    out.mount_wrench = mount_wrench(data_);
    out.cg_wrench = cg_wrench(boom, out.mount_wrench);

    // 5. Truck: dynamic wheel loads and stability.
    truck::TruckInputs<S> tin;
    tin.cg_wrench = out.cg_wrench;
    tin.gravity_mps2 = g_truck;
    // Start the ride model at rest under the boom as it is now, not with a jump: a
    // quasi-static solve on every INIT tick and on the tick that enters RUN from INIT,
    // one a tick (so no tick pays for several). Under a measured attitude the slope
    // depends on the lean the solve finds; each tick's solve starts from the lean the
    // last one found, so the INIT ticks are fixed-point passes (the lean per unit of
    // slope is ~0.1: three ticks leave ~1e-3 of the first error), and the ride model
    // does not start off its equilibrium and drift.
    if (seed_truck_ || out.fault.state == control::SystemState::kInit ||
        (out.fault.entered && out.fault.previous == control::SystemState::kInit)) {
      paths |= tick_path::kTruckSeeded;
      truck_data_.state = truck::assess_truck(truck, tin, config_.stability).equilibrium;
      seed_truck_ = false;
    }
    if (truck::truck_step(truck, truck_data_, tin, dt) != truck::StepStatus::kOk) ++counters_.truck_rejected_steps;
    out.wheel_loads = truck_data_.loads;
    out.stability = truck::evaluate_stability(truck, truck_data_.loads, out.cg_wrench, g_truck, config_.stability);

    // 6. Envelope, a load-moment limiter on the centre-of-pressure margin [m]: the
    //    margin of the boom held at its measured pose, and held where the operator's
    //    motion takes it after the lookahead (measured pose + lookahead x the
    //    reference's path velocity); slows or refuses margin-reducing motion. Held
    //    (static) margins on both sides: the estimator's accelerations carry the
    //    encoders' quantisation noise, which would make a dynamic margin jump by
    //    decimetres and flip the verdict from tick to tick.
    //    Gravity along the truck's attitude, the slope plus the lean of the sprung body
    //    that the ride model estimates: leaning towards the boom moves the centre of
    //    pressure outwards (by ~0.07 m at full reach with a heavy platform).
    //    A measured attitude is taken as it is (the real lean, not the model's).
    const S lean_roll = measured ? in.chassis_roll_rad : slope_roll + truck_data_.state.roll_rad;
    const S lean_pitch = measured ? in.chassis_pitch_rad : slope_pitch + truck_data_.state.pitch_rad;
    const Vec3<S> g_leaning = truck::gravity_in_truck(truck.gravity_mps2, lean_roll, lean_pitch);
    out.slope_roll_rad = slope_roll;
    out.slope_pitch_rad = slope_pitch;
    out.attitude_roll_rad = lean_roll;
    out.attitude_pitch_rad = lean_pitch;
    const VecN<S, N> q_pred = x.q + config_.envelope_lookahead_s * reference_.path_qd();
    out.margin =
        truck::applied_cop_margin(truck, truck::held_boom_cg_wrench(boom, data_, x.q, g_leaning), g_leaning);
    out.margin_predicted =
        truck::applied_cop_margin(truck, truck::held_boom_cg_wrench(boom, data_, q_pred, g_leaning), g_leaning);
    out.envelope = envelope_.limit(reference_.path_qd(), out.margin, out.margin_predicted, out.payload.overload,
                                   out.payload.unweighed);
    if (out.envelope.velocity_scale < S(1)) {
      ++counters_.envelope_limited_ticks;
      paths |= tick_path::kEnvelopeSlowing;
    }
    if (out.envelope.reason == control::EnvelopeReason::kMarginInvalid && run) {
      pending_fault_ = control::FaultCause::kStabilityInvalid;
    }

    // 7. Reference, slowed by the envelope (held still outside RUN).
    //    A replan in motion takes its share of the search here; decided, it is counted.
    const bool searching = reference_.planning();
    const std::uint32_t planned_before = reference_.counters().moves_planned;
    control::ReferenceStatus ref_status = control::ReferenceStatus::kOk;
    out.reference = reference_.step(run ? dt : S(0), run ? out.envelope.velocity_scale : S(0), &ref_status);
    paths |= searching ? tick_path::kReplanSearch : TickPaths{0};
    counters_.set_points_accepted += static_cast<std::uint32_t>(searching && reference_.counters().moves_planned != planned_before);
    counters_.set_points_refused += static_cast<std::uint32_t>(ref_status == control::ReferenceStatus::kReplanInfeasible);

    // 8. Control law for the state. Gravity torques are computed every tick so the
    //    cost does not depend on the state.
    //    Gravity is taken along the truck's attitude: the slope plus the lean of the
    //    sprung body under the boom that the ride model estimates (at full reach the
    //    truck leans ~0.04 rad, which tilts the turntable's axis enough to leave a
    //    visible error if the compensation assumed the slope alone).
    BaseMotion<S> control_base = base;
    // (The envelope's lean_roll/lean_pitch above; without lean, the RNE's slope gravity.)
    // A measured attitude is always the one to compensate along: it has the real lean.
    control_base.gravity_mps2 = config_.compensate_truck_lean | measured
                                    ? gravity_in_frame0(boom.gravity_mps2, lean_roll, lean_pitch, boom.mount_yaw_rad)
                                    : base.gravity_mps2;
    const VecN<S, N> g = gravity_torques(boom, data_, x.q, control_base.gravity_mps2);
    // The tracking effort too, in every state (used in kTrack only): the tick's cost
    // does not depend on the state.
    const VecN<S, N> tracking = track_effort(out.reference, x, g, control_base);
    VecN<S, N> effort = VecN<S, N>::Zero();
    switch (out.fault.actuation) {
      case control::Actuation::kTrack:
        // Not yet weighed (payload_belief.hpp): the valves hold the boom (kHold, no
        // effort), so the efforts measured are its static load and nothing sags under
        // a payload heavier than believed.
        effort = out.payload.unweighed ? VecN<S, N>(VecN<S, N>::Zero()) : tracking;
        paths |= out.payload.unweighed ? tick_path::kWeighingHold : TickPaths{0};
        out.mode = out.payload.unweighed ? control::ActuatorMode::kHold : control::ActuatorMode::kEffort;
        break;
      case control::Actuation::kHoldPosition:
        // Input stale: no servoing on a state the estimator can only extrapolate (it
        // would drive the boom by stale data). kHold: the load-holding valves lock the
        // joints and the actuators ignore efforts, so none is sent (docs/can.md).
        out.mode = control::ActuatorMode::kHold;
        break;
      case control::Actuation::kSafe:
        // The same command as above: valves locked, zero efforts.
        out.mode = control::ActuatorMode::kHold;
        break;
      case control::Actuation::kNone:
      default:
        out.mode = control::ActuatorMode::kDisabled;
        break;
    }
    out.command = control::saturate_effort(effort, config_.effort_max, effort_counters_);
    if (out.command.status == control::EffortStatus::kNonFiniteInput) {
      ++counters_.non_finite_commands;
      pending_fault_ = control::FaultCause::kNonFiniteCommand;
      out.command.effort.setZero();
      out.mode = control::ActuatorMode::kHold;
    }
    last_mode_ = out.mode;
    last_reference_q_ = out.reference.q;
    last_saturated_ = out.command.saturated;
    was_running_ = run;
    out.counters = counters_;
    out.paths = paths;
    return ExecutiveStatus::kOk;
  }

  const ExecutiveConfig<S, N>& config() const { return config_; }
  const control::FaultMonitor& fault_monitor() const { return fault_; }
  const control::EstimatorCounters& estimator_counters() const { return estimator_.counters(); }
  const control::EffortCounters& effort_counters() const { return effort_counters_; }
  const control::SupervisionCounters& supervision_counters() const { return supervisor_.counters(); }
  const control::PayloadCounters& payload_counters() const { return payload_estimator_.counters(); }
  // The boom as the executive models it now (the payload it believes).
  const Model<S, N>& believed_model() const { return model_; }
  // Where the reference comes to rest: the present move's set point (or where it holds).
  const VecN<S, N>& reference_target() const { return reference_.target(); }

 private:

  // The sprung body's lean the ride model has, where the truck leans.
  // The chassis attitude before this tick's ride step: measured, or the slope plus the
  // ride model's lean of the last tick (the payload estimator's and the overload
  // check's gravity, which come before the ride step).
  S chassis_roll(const TickInput<S, N>& in) const {
    return in.attitude_measured ? in.chassis_roll_rad : in.slope_roll_rad + truck_data_.state.roll_rad;
  }
  S chassis_pitch(const TickInput<S, N>& in) const {
    return in.attitude_measured ? in.chassis_pitch_rad : in.slope_pitch_rad + truck_data_.state.pitch_rad;
  }
  S model_lean_roll() const { return config_.compensate_truck_lean ? truck_data_.state.roll_rad : S(0); }
  S model_lean_pitch() const { return config_.compensate_truck_lean ? truck_data_.state.pitch_rad : S(0); }

  VecN<S, N> track_effort(const control::ReferenceSample<S, N>& r, const control::JointState<S, N>& x,
                          const VecN<S, N>& g, const BaseMotion<S>& base) {
    switch (config_.controller) {
      case ControllerKind::kPd: return control::pd_effort(config_.pd, r.q, r.qd, x.q, x.qd);
      case ControllerKind::kComputedTorque:
        return control::computed_torque_effort(config_.computed_torque, model_, data_, r.q, r.qd, r.qdd, x.q, x.qd,
                                               base);
      case ControllerKind::kPdGravity:
      default: return control::pd_gravity_effort(config_.pd, r.q, r.qd, x.q, x.qd, g);
    }
  }

  const Model<S, N>* boom_ = nullptr;  // as configured (the machine file's payload)
  Model<S, N> model_{};                // the same with the payload believed now
  RigidBody<S> unloaded_last_{};       // model_'s last body without any payload
  control::PayloadEstimator<S, N> payload_estimator_{};
  control::PayloadBeliefTracker<S> payload_belief_{};
  const truck::TruckModel<S>* truck_ = nullptr;
  ExecutiveConfig<S, N> config_{};
  Data<S, N> data_{};
  control::JointEstimator<S, N> estimator_{};
  control::ReferenceGenerator<S, N> reference_{};
  control::EnvelopeProtection<S, N> envelope_{};
  control::FaultMonitor fault_{};
  control::EffortCounters effort_counters_{};
  truck::TruckData<S> truck_data_{};
  std::uint32_t last_set_point_seq_ = 0;
  control::FaultCause pending_fault_ = control::FaultCause::kNone;
  control::ActuatorMode last_mode_ = control::ActuatorMode::kDisabled;  // the previous tick's command
  VecN<S, N> resume_target_ = VecN<S, N>::Zero();  // the move a HOLD interrupted
  S resume_remaining_s_ = S(0);
  bool resume_pending_ = false;
  control::Supervisor<S, N> supervisor_{};
  VecN<S, N> last_reference_q_ = VecN<S, N>::Zero();
  control::PayloadSampleFilter<S, N> payload_filter_{};
  control::JointMask last_saturated_ = 0;
  bool was_running_ = false;
  bool seed_truck_ = true;
  ExecutiveCounters counters_{};
};

// The executive for the shipped booms: the default 5-joint boom in double and float, the
// paper's 4-joint boom in double. src/ecu defines them (EXTERN empty); every other user
// links that code, so the no-heap symbol check on the core archive reads what runs.
#define BOOMRT_EXECUTIVE_INSTANTIATION(EXTERN, S, N) EXTERN template class Executive<S, N>;
#define BOOMRT_SHIPPED_EXECUTIVES(EXTERN) BOOMRT_FOR_EACH_SHIPPED_BOOM(BOOMRT_EXECUTIVE_INSTANTIATION, EXTERN)

BOOMRT_SHIPPED_EXECUTIVES(extern)

}  // namespace boomrt::ecu
