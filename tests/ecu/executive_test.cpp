// The per-tick executive closed around a forward-dynamics plant: the paper's
// Simulations 1 and 2 converge, plain PD leaves its gravity error, the fault state
// machine reacts in its configured number of ticks, envelope protection slows a
// slew that would tip the truck, and 100,000 ticks allocate nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "alloc_counter.hpp"
#include "boomrt/ecu/actuator_mode_wire.hpp"
#include "boomrt/ecu/executive.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boom_plant.hpp"
#include "shipped_machines.hpp"

namespace boomrt::test {
namespace {

constexpr double kDt = 0.001;
constexpr double kHalfDegree = 0.5 * M_PI / 180.0;

struct Rig {
  config::MachineConfig<5> cfg;
  Model<double, 5> boom;
  truck::TruckModel<double> truck;
  ecu::ExecutiveConfig<double, 5> ecfg;
  ecu::Executive<double, 5> exec;
  BoomPlant<5> plant;
  ecu::TickInput<double, 5> in;
  ecu::TickOutput<double, 5> out;
  std::uint64_t now_us = 0;

  explicit Rig(ecu::ControllerKind kind = ecu::ControllerKind::kPdGravity, double payload_kg = -1) {
    cfg = default_machine();
    if (payload_kg >= 0) cfg.boom.payload.mass_kg = payload_kg;
    EXPECT_TRUE(build_model(cfg.boom, boom).ok());
    truck::TruckField f;
    EXPECT_EQ(truck::build_truck(cfg.truck, truck, &f), truck::BuildStatus::kOk);
    ecfg = ecu::executive_config_for(boom, cfg.control.kp, cfg.control.kd);
    ecfg.controller = kind;
    ecfg.compensate_truck_lean = false;  // the rig's plant sits on a rigid base: no lean
    // The paper's Kd on the default light joints (extension 299 kg, bucket about
    // 150 kg m^2 with its payload) puts a closed-loop pole near Kd / inertia ~ 100-300 1/s,
    // which a 1 kHz loop on an estimated velocity turns into a limit cycle. These rigs
    // keep the paper's gains on the three heavy joints and damp the light ones less.
    ecfg.pd.kd[3] = 8000.0;
    ecfg.pd.kd[4] = 9000.0;
    ecfg.stability = cfg.stability;
    // The paper's gains put fast closed-loop poles on the light bucket and extension
    // joints (Kd / inertia ~ 300 1/s): the velocity estimate must not lag there.
    ecfg.estimator.bandwidth_hz.setConstant(50.0);
    EXPECT_EQ(exec.configure(boom, truck, ecfg), ecu::ExecutiveConfigError::kOk);
    plant.model = &boom;
  }

  // One tick: sensors -> executive -> plant. `sensors` false: no fresh samples.
  void tick(bool sensors = true) {
    in.now_us = now_us;
    in.q_measured = plant.measured();
    in.fresh = sensors ? control::all_joints<5>() : 0U;
    ASSERT_EQ(exec.step(in, out), ecu::ExecutiveStatus::kOk);
    plant.step(out.command.effort, ecu::to_wire(out.mode), kDt);  // the plant reads the wire
    now_us += 1000;
    in.reset_request = false;
    in.overrun = false;
  }

  void run_until_running() {
    for (int k = 0; k < 200 && out.fault.state != control::SystemState::kRun; ++k) tick();
    ASSERT_EQ(out.fault.state, control::SystemState::kRun);
  }

  void command(const VecN<double, 5>& target, double move_time_s) {
    in.set_point = target;
    in.move_time_s = move_time_s;
    ++in.set_point_seq;
  }

  // Time after which every joint stays within 0.5 degrees (5 mm for the extension)
  // of `target`, running for `seconds`; -1 when it never settles.
  double settle(const VecN<double, 5>& target, double seconds) {
    double settled_at = -1;
    for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) {
      tick();
      bool inside = true;
      for (int i = 0; i < 5; ++i) {
        const double tol = boom.type[static_cast<std::size_t>(i)] == JointType::kPrismatic ? 0.005 : kHalfDegree;
        inside = inside && std::abs(plant.q[i] - target[i]) <= tol;
      }
      if (!inside) {
        settled_at = -1;
      } else if (settled_at < 0) {
        settled_at = k * kDt;
      }
    }
    return settled_at;
  }
};

VecN<double, 5> pose(double a, double b, double c, double d, double e) {
  VecN<double, 5> q;
  q << a, b, c, d, e;
  return q;
}

TEST(Executive, PaperSimulation1ConvergesWithPdAndGravityCompensation) {
  Rig rig;
  rig.plant.q = pose(0, 0.261799, 0, 0, 0);
  rig.run_until_running();
  const VecN<double, 5> target = pose(1.0472, 0.261799, 0, 0, 0);
  rig.command(target, 3.0);
  const double t = rig.settle(target, 10.0);
  RecordProperty("settling_time_s", std::to_string(t));
  EXPECT_GE(t, 2.0);  // the reference takes 3 s; the boom cannot arrive much earlier
  EXPECT_LE(t, 6.0);  // measured 5.4 s: the turntable trails its reference under PD
  EXPECT_LT((rig.plant.q - target).cwiseAbs().maxCoeff(), 0.002) << rig.plant.q.transpose() << " est " << rig.out.estimate.q.transpose() << " ref " << rig.out.reference.q.transpose() << " eff " << rig.out.command.effort.transpose() << " cause " << int(rig.out.fault.cause);
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kRun);
}

TEST(Executive, PaperSimulation2ConvergesWithComputedTorque) {
  Rig rig(ecu::ControllerKind::kComputedTorque);
  rig.plant.q = pose(0.785398, 0.261799, 0, 0, 0);
  rig.run_until_running();
  const VecN<double, 5> target = pose(0.785398, 0.261799, 0.523599, 0, 0);
  rig.command(target, 3.0);
  const double t = rig.settle(target, 8.0);
  RecordProperty("settling_time_s", std::to_string(t));
  EXPECT_GE(t, 2.0);
  EXPECT_LE(t, 4.5);
  EXPECT_LT((rig.plant.q - target).cwiseAbs().maxCoeff(), 0.002);
}

TEST(Executive, PlainPdLeavesTheGravityErrorThatGOverKpPredicts) {
  Rig rig(ecu::ControllerKind::kPd);
  rig.plant.q = pose(0, 0.261799, 0, 0, 0);
  rig.run_until_running();
  const VecN<double, 5> target = pose(0, 0.5, 0.3, 0, 0);
  rig.command(target, 2.0);
  rig.settle(target, 10.0);
  Data<double, 5> data;
  const VecN<double, 5> g = gravity_torques(rig.boom, data, rig.plant.q);
  for (int i = 1; i <= 2; ++i) {
    const double predicted = -g[i] / rig.ecfg.pd.kp[i];
    const double actual = rig.plant.q[i] - target[i];
    EXPECT_LT(actual, -1e-3) << "joint " << i << " sags under gravity";
    EXPECT_NEAR(actual, predicted, 0.02 * std::abs(predicted)) << "joint " << i;
  }
}

TEST(Executive, StaleInputHoldsThenFaultsAndResetRecovers) {
  Rig rig;
  rig.plant.q = pose(0.3, 0.4, 0.2, 0.1, -0.1);
  rig.run_until_running();
  const control::FaultConfig& fc = rig.ecfg.fault;
  int ticks = 0;
  while (rig.out.fault.state == control::SystemState::kRun && ticks < 1000) {
    rig.tick(false);
    ++ticks;
  }
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kHold);
  EXPECT_LE(ticks, static_cast<int>(fc.stale_after_ticks) + 1);
  // HOLD never servos on extrapolated state: the load-holding valves hold the boom.
  EXPECT_EQ(rig.out.mode, control::ActuatorMode::kHold);
  const VecN<double, 5> held = rig.plant.q;
  ticks = 0;
  while (rig.out.fault.state == control::SystemState::kHold && ticks < 10000) {
    rig.tick(false);
    ++ticks;
  }
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kFault);
  EXPECT_EQ(rig.out.fault.cause, control::FaultCause::kInputStale);
  EXPECT_LE(ticks, static_cast<int>(fc.hold_max_ticks) + 1);
  EXPECT_LT((rig.plant.q - held).cwiseAbs().maxCoeff(), 0.01) << "the boom was held, not driven";
  EXPECT_EQ(rig.out.mode, control::ActuatorMode::kHold);
  // Latched: fresh input alone does not clear it; a reset with fresh input does.
  for (int k = 0; k < 50; ++k) rig.tick();
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kFault);
  rig.in.reset_request = true;
  rig.tick();
  rig.run_until_running();
}

// A sensor gap in mid-move: HOLD stops the boom, and back in RUN the move goes on
// to the operator's set point (it is repeated, not re-sent, so nothing else would
// restart it), arriving and settling there.
TEST(Executive, AMoveInterruptedByAHoldResumesToItsSetPoint) {
  Rig rig;
  rig.plant.q = pose(0.785398, 0.261799, 0, 0, 0);
  rig.run_until_running();
  const VecN<double, 5> target = pose(0.785398, 0.261799, 0.523599, 0, 0);
  rig.command(target, 1.5);
  for (int k = 0; k < 800; ++k) rig.tick();  // 0.8 s into the 1.5 s move
  const double before = rig.plant.q[2];
  ASSERT_GT(before, 0.1);
  ASSERT_LT(before, 0.45);
  while (rig.out.fault.state == control::SystemState::kRun) rig.tick(false);
  ASSERT_EQ(rig.out.fault.state, control::SystemState::kHold);
  for (int k = 0; k < 300; ++k) rig.tick(false);  // a 0.3 s gap
  const double held = rig.plant.q[2];
  EXPECT_LT(std::abs(held - before), 0.02) << "held, not driven";
  EXPECT_EQ(rig.out.counters.moves_resumed, 0U);
  rig.run_until_running();
  EXPECT_EQ(rig.out.counters.moves_resumed, 1U);
  const double t = rig.settle(target, 4.0);
  EXPECT_GE(t, 0.0) << "the interrupted move never arrived: upper boom at " << rig.plant.q[2];
  EXPECT_LT((rig.plant.q - target).cwiseAbs().maxCoeff(), 0.002);
}

// A set point mid-move is searched over kReplanSteps ticks (the path bit on each),
// counted as accepted on the tick it takes over, and the move then goes to it. A HOLD
// while it is searched resumes it, not the move it was to replace.
TEST(Executive, ASetPointMidMoveIsSearchedOverItsTicksThenCountedAndFollowed) {
  using Gen = control::ReferenceGenerator<double, 5>;
  Rig rig;
  rig.plant.q = pose(0.785398, 0.261799, 0, 0, 0);
  rig.run_until_running();
  rig.command(pose(0.785398, 0.261799, 0.523599, 0, 0), 1.5);
  rig.tick();
  EXPECT_EQ(rig.out.paths & ecu::tick_path::kSetPointAtRest, ecu::tick_path::kSetPointAtRest);
  for (int k = 0; k < 500; ++k) rig.tick();
  const std::uint32_t accepted = rig.out.counters.set_points_accepted;
  const VecN<double, 5> second = pose(0.6, 0.3, 0.2, 0, 0);
  rig.command(second, 1.0);
  int searching = 0;
  for (int k = 0; k < Gen::kReplanSteps; ++k) {
    rig.tick();
    searching += (rig.out.paths & ecu::tick_path::kReplanSearch) != 0U ? 1 : 0;
    EXPECT_EQ(rig.out.counters.set_points_accepted, accepted + (k + 1 == Gen::kReplanSteps ? 1U : 0U)) << k;
  }
  EXPECT_EQ(searching, Gen::kReplanSteps);
  rig.tick();
  EXPECT_EQ(rig.out.paths & ecu::tick_path::kReplanSearch, 0U);
  EXPECT_GE(rig.settle(second, 4.0), 0.0);

  // A third set point, and the sensors lost while it is searched.
  const VecN<double, 5> third = pose(0.7, 0.3, 0.4, 0, 0);
  rig.command(pose(0.785398, 0.261799, 0.523599, 0, 0), 1.5);
  for (int k = 0; k < 500; ++k) rig.tick();
  rig.command(third, 1.0);
  rig.tick();
  while (rig.out.fault.state == control::SystemState::kRun) rig.tick(false);
  ASSERT_EQ(rig.out.fault.state, control::SystemState::kHold);
  rig.run_until_running();
  EXPECT_GE(rig.settle(third, 5.0), 0.0) << "upper boom at " << rig.plant.q[2];
}

// A joint that cannot follow (its actuator stuck: the plant ignores its effort) is
// noticed: HOLD once it is off its reference beyond the bound for the configured time,
// then a latched FAULT with cause kTrackingLost -- never RUN with the boom astray.
TEST(Executive, AJointThatCannotFollowHoldsThenFaultsWithItsCause) {
  Rig rig;
  rig.ecfg.supervision.tracking_error_max.setConstant(0.05);
  rig.ecfg.supervision.tracking_time_s = 0.3;
  rig.ecfg.fault.supervision_hold_ticks = 200;
  ASSERT_EQ(rig.exec.configure(rig.boom, rig.truck, rig.ecfg), ecu::ExecutiveConfigError::kOk);
  rig.plant.q = pose(0.785398, 0.261799, 0, 0, 0);
  rig.run_until_running();
  rig.command(pose(0.785398 + 0.8, 0.261799, 0, 0, 0), 2.0);  // slew the turntable
  int k = 0;
  while (rig.out.fault.state == control::SystemState::kRun && k < 5000) {
    rig.plant.qd[0] = 0.0;  // the turntable's drive is stuck
    rig.tick();
    ++k;
  }
  ASSERT_EQ(rig.out.fault.state, control::SystemState::kHold);
  EXPECT_EQ(rig.out.fault.cause, control::FaultCause::kTrackingLost);
  // Off by 0.05 rad comes ~0.45 s into the move's quintic; then 0.3 s more.
  EXPECT_GT(k, 500);
  EXPECT_LT(k, 1200);
  for (int j = 0; j < 199; ++j) rig.tick();
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kHold);
  rig.tick();
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kFault);
  EXPECT_EQ(rig.out.fault.cause, control::FaultCause::kTrackingLost);
  EXPECT_EQ(rig.exec.supervision_counters().tracking_lost, 1U);
}

// A latched FAULT forgets the move: after the reset the boom stays where it is.
TEST(Executive, AMoveInterruptedByAFaultIsNotResumedAfterTheReset) {
  Rig rig;
  rig.plant.q = pose(0.785398, 0.261799, 0, 0, 0);
  rig.run_until_running();
  rig.command(pose(0.785398, 0.261799, 0.523599, 0, 0), 1.5);
  for (int k = 0; k < 800; ++k) rig.tick();
  while (rig.out.fault.state != control::SystemState::kFault) rig.tick(false);
  for (int k = 0; k < 20; ++k) rig.tick();
  rig.in.reset_request = true;
  rig.tick();
  rig.run_until_running();
  const VecN<double, 5> stopped = rig.plant.q;
  for (int k = 0; k < 2000; ++k) rig.tick();
  EXPECT_EQ(rig.out.counters.moves_resumed, 0U);
  EXPECT_LT((rig.plant.q - stopped).cwiseAbs().maxCoeff(), 0.01);
}

// A sensor node free-running at the loop's rate, in phase with it, delivers its
// samples 0 and 2 to a tick; as a tick sees them: every other tick.
TEST(Executive, SamplesEveryOtherTickReachRunOnlyWhenTheInputMayBeOneTickOld) {
  {
    Rig strict;  // input_max_age_ticks = 1: a sample every tick or the input is stale
    ASSERT_EQ(strict.ecfg.fault.input_max_age_ticks, 1U);
    for (int k = 0; k < 400; ++k) strict.tick(k % 2 == 0);
    EXPECT_EQ(strict.out.fault.state, control::SystemState::kInit) << "never init_valid_ticks valid in a row";
  }
  Rig rig;
  rig.ecfg.fault.input_max_age_ticks = 2;
  ASSERT_EQ(rig.exec.configure(rig.boom, rig.truck, rig.ecfg), ecu::ExecutiveConfigError::kOk);
  const control::FaultConfig& fc = rig.ecfg.fault;
  std::uint32_t k = 0;
  while (rig.out.fault.state == control::SystemState::kInit && k < 400) rig.tick(k++ % 2 == 0);
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kRun);
  EXPECT_EQ(k, fc.init_valid_ticks) << "every tick valid from the first sample on";
  for (int j = 0; j < 300; ++j) rig.tick(k++ % 2 == 0);
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kRun) << "stays running on every other sample";
  // The sensor stops after a tick with a sample: the stale count starts one tick later.
  if (k % 2 == 0) rig.tick(k++ % 2 == 0);
  rig.tick(true);
  std::uint32_t to_hold = 0;
  while (rig.out.fault.state == control::SystemState::kRun && to_hold < 100) {
    rig.tick(false);
    ++to_hold;
  }
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kHold);
  EXPECT_EQ(to_hold, fc.stale_after_ticks + fc.input_max_age_ticks - 1U);
}

TEST(Executive, AnInputAgeBeyondTheEstimatorsMissedCountIsRefused) {
  Rig rig;
  ecu::ExecutiveConfig<double, 5> c = rig.ecfg;
  c.fault.input_max_age_ticks = c.estimator.reacquire_after_missed + 1U;
  EXPECT_EQ(rig.exec.configure(rig.boom, rig.truck, c), ecu::ExecutiveConfigError::kInputMaxAge);
  c.fault.input_max_age_ticks = 0;
  EXPECT_EQ(rig.exec.configure(rig.boom, rig.truck, c), ecu::ExecutiveConfigError::kFault);
  c.fault.input_max_age_ticks = c.estimator.reacquire_after_missed;
  EXPECT_EQ(rig.exec.configure(rig.boom, rig.truck, c), ecu::ExecutiveConfigError::kOk);
}

TEST(Executive, StartUpWithoutSensorsFaultsAfterTheTimeoutWithoutActuating) {
  Rig rig;
  const std::uint32_t timeout = rig.ecfg.fault.startup_timeout_ticks;
  for (std::uint32_t k = 0; k < timeout + 2 && rig.out.fault.state != control::SystemState::kFault; ++k) {
    rig.tick(false);
    if (rig.out.fault.state == control::SystemState::kInit) {
      ASSERT_EQ(rig.out.mode, control::ActuatorMode::kDisabled);
      ASSERT_EQ(rig.out.command.effort.cwiseAbs().maxCoeff(), 0.0);
    }
  }
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kFault);
  EXPECT_EQ(rig.out.fault.cause, control::FaultCause::kStartupTimeout);
  EXPECT_GE(rig.out.counters.ticks, timeout);
  EXPECT_LE(rig.out.counters.ticks, timeout + 1);
}

TEST(Executive, OverrunBurstFaults) {
  Rig rig;
  rig.run_until_running();
  for (std::uint32_t k = 0; k < rig.ecfg.fault.overrun_limit && rig.out.fault.state == control::SystemState::kRun;
       ++k) {
    rig.in.overrun = true;
    rig.tick();
  }
  EXPECT_EQ(rig.out.fault.state, control::SystemState::kFault);
  EXPECT_EQ(rig.out.fault.cause, control::FaultCause::kOverrunBurst);
}

TEST(Executive, EnvelopeProtectionSlowsASlewThatWouldTipTheTruck) {
  // A heavy payload at full reach: forward over the cab is stable, the side is not.
  Rig rig(ecu::ControllerKind::kPdGravity, 420.0);
  rig.plant.q = pose(0, 0.0, 0, 1.2, 0);
  rig.run_until_running();
  ASSERT_GT(rig.out.margin, rig.ecfg.envelope.warning_margin);
  rig.command(pose(1.5707963, 0.0, 0, 1.2, 0), 4.0);
  double min_margin = 1e9;
  bool slowed = false;
  for (int k = 0; k < 12000; ++k) {
    rig.tick();
    min_margin = std::min(min_margin, rig.out.margin);
    slowed = slowed || rig.out.envelope.reason == control::EnvelopeReason::kSlowed;
  }
  EXPECT_TRUE(slowed);
  // The slowing goes to zero at the limit: the slew comes to a stop before it.
  EXPECT_LT(rig.out.envelope.velocity_scale, 0.2);
  EXPECT_GT(rig.out.margin, rig.ecfg.envelope.limit_margin);
  EXPECT_GT(rig.out.counters.envelope_limited_ticks, 0u);
  EXPECT_LT(rig.plant.q[0], 1.5) << "the slew was stopped short of the side";
  EXPECT_GT(min_margin, 0.5 * rig.ecfg.envelope.limit_margin) << "the truck kept its wheels loaded";
  // Turning back (margin-increasing) is allowed.
  rig.command(pose(0, 0.0, 0, 1.2, 0), 4.0);
  for (int k = 0; k < 8000; ++k) rig.tick();
  EXPECT_LT(std::abs(rig.plant.q[0]), 0.02);
}

// A measured chassis attitude already holds the sprung body's lean: the holding
// effort (gravity compensation at the held pose) is the gravity torque along the
// measurement exactly, on a truck whose ride model leans under the boom, not along
// the measurement plus the model's lean. The gravity torques come from core's
// gravity_torques directly, outside the executive.
TEST(Executive, AMeasuredAttitudeIsCompensatedAsItIsWithoutAddingTheModelsLean) {
  Rig rig;
  rig.ecfg.compensate_truck_lean = true;  // the ride model leans under the boom
  ASSERT_EQ(rig.exec.configure(rig.boom, rig.truck, rig.ecfg), ecu::ExecutiveConfigError::kOk);
  const double roll = 0.06, pitch = -0.02;  // left side up, nose up (ISO 8855)
  rig.plant.base.gravity_mps2 = gravity_in_frame0(rig.boom.gravity_mps2, roll, pitch, rig.boom.mount_yaw_rad);
  rig.in.attitude_measured = true;
  rig.in.chassis_roll_rad = roll;
  rig.in.chassis_pitch_rad = pitch;
  rig.plant.q = pose(1.5708, 0.5, 0.3, 0.6, -0.3);  // over the side: the model leans
  rig.run_until_running();
  const VecN<double, 5> start = rig.plant.q;
  for (int k = 0; k < 3000; ++k) rig.tick();
  // Holding its pose in RUN (PD with gravity compensation, no set point): with gravity
  // along the measured attitude the boom stays within a few encoder steps; the lean
  // counted twice (below: > 100 N m off) would leave over 1 mrad of sag (100 / kp).
  EXPECT_LT((rig.plant.q - start).cwiseAbs().maxCoeff(), 2e-4) << (rig.plant.q - start).transpose();
  Data<double, 5> data;
  const VecN<double, 5> along_measured = gravity_torques(
      rig.boom, data, rig.out.estimate.q, gravity_in_frame0(rig.boom.gravity_mps2, roll, pitch, rig.boom.mount_yaw_rad));
  // The ride model leans here (its quasi-static lean under this wrench, from the truck
  // model directly), so counting that lean again would have shown.
  truck::TruckInputs<double> tin;
  tin.cg_wrench = rig.out.cg_wrench;
  tin.gravity_mps2 = truck::gravity_in_truck(rig.truck.gravity_mps2, roll, pitch);
  const truck::TruckState<double> lean = truck::assess_truck(rig.truck, tin, rig.ecfg.stability).equilibrium;
  EXPECT_GT(std::fabs(lean.roll_rad), 0.005);
  const VecN<double, 5> lean_twice = gravity_torques(
      rig.boom, data, rig.out.estimate.q,
      gravity_in_frame0(rig.boom.gravity_mps2, roll + lean.roll_rad, pitch + lean.pitch_rad, rig.boom.mount_yaw_rad));
  EXPECT_GT((lean_twice - along_measured).cwiseAbs().maxCoeff(), 100.0);
  // And an invalid attitude is an input fault of its own: HOLD after its ticks in RUN.
  for (int k = 0; k < 100; ++k) rig.tick();
  ASSERT_EQ(rig.out.fault.state, control::SystemState::kRun);
  rig.in.attitude_valid = false;
  std::uint32_t ticks = 0;
  while (rig.out.fault.state == control::SystemState::kRun && ticks < 1000) {
    rig.tick();
    ++ticks;
  }
  EXPECT_EQ(ticks, rig.ecfg.fault.attitude_stale_after_ticks);
  EXPECT_EQ(rig.out.fault.cause, control::FaultCause::kAttitudeInvalid);
}

TEST(Executive, HundredThousandTicksAllocateNothing) {
  Rig rig;
  rig.plant.q = pose(0, 0.261799, 0, 0, 0);
  rig.run_until_running();
  rig.command(pose(1.0472, 0.4, 0.2, 0.3, -0.1), 5.0);
  AllocationScope scope;
  for (int k = 0; k < 100000; ++k) {
    rig.in.now_us = rig.now_us;
    rig.in.q_measured = rig.plant.measured();
    rig.in.fresh = control::all_joints<5>();
    ASSERT_EQ(rig.exec.step(rig.in, rig.out), ecu::ExecutiveStatus::kOk);
    rig.now_us += 1000;
  }
  EXPECT_EQ(scope.allocations(), 0u);
}

// The ECU told the rated load, the boom carrying another: the executive weighs it on
// its valves from the measured efforts (the static load the holding valves carry),
// then believes the estimate. Efforts at 100 Hz: in kEffort what the actuators
// applied, held what the locked joints carry (the truth model's gravity torques).
// The plant's base does not move, so the executive is told it stands rigid
// (compensate_truck_lean false): weighing along a lean its ride model estimates,
// which this base does not have, would come out 3 % low with a level platform.
struct PayloadRig : Rig {
  Model<double, 5> truth;

  PayloadRig(double true_kg, bool estimate) : Rig() {
    ModelParams<double, 5> p = cfg.boom;
    p.payload.mass_kg = true_kg;
    EXPECT_TRUE(build_model(p, truth).ok());
    ecfg.payload.estimate = estimate;
    ecfg.payload.rated_kg = 159;
    ecfg.payload_estimator.prior_mass_kg = cfg.boom.payload.mass_kg;
    ecfg.payload_estimator.effort_sigma.setConstant(700.0);
    ecfg.payload_estimator.forgetting = std::exp(-0.01 / 2.0);
    ecfg.payload_estimator.min_effective_updates = 30;
    ecfg.compensate_truck_lean = false;
    EXPECT_EQ(exec.configure(boom, truck, ecfg), ecu::ExecutiveConfigError::kOk);
    plant.model = &truth;
  }

  void tick_with_efforts() {
    const bool sample = (now_us / 1000) % 10 == 0;
    in.efforts_fresh = sample;
    if (sample) {
      Data<double, 5> d;
      in.effort_measured = out.mode == control::ActuatorMode::kEffort
                               ? VecN<double, 5>(out.command.effort)
                               : gravity_torques(truth, d, plant.q);
    }
    tick();
  }
};

// With the bucket on its lower stop and with the platform level (bucket off its stop).
class WeighsOnValves : public ::testing::TestWithParam<double> {};

TEST_P(WeighsOnValves, BeforeItMovesThenCompensatesTheTrueLoad) {
  const double bucket = GetParam();
  const VecN<double, 5> start = pose(0.0, 0.6, 0.2, 0.6, bucket);
  const VecN<double, 5> target = pose(0.5, 0.6, 0.2, 0.6, bucket);
  double sag_on = 0;
  double sag_off = 0;
  for (const bool estimate : {true, false}) {
    PayloadRig rig(185.0, estimate);
    rig.plant.q = start;
    for (int k = 0; k < 200 && rig.out.fault.state != control::SystemState::kRun; ++k) rig.tick_with_efforts();
    ASSERT_EQ(rig.out.fault.state, control::SystemState::kRun);
    rig.command(target, 2.0);
    int held_ticks = 0;
    for (int k = 0; k < 8000; ++k) {
      rig.tick_with_efforts();
      if (rig.out.payload.unweighed) {
        ++held_ticks;
        EXPECT_EQ(rig.out.mode, control::ActuatorMode::kHold);
        EXPECT_EQ(rig.out.envelope.reason, control::EnvelopeReason::kPayloadUnknown);
        EXPECT_EQ(rig.plant.q, start) << "the boom waits on its valves";
      }
    }
    SCOPED_TRACE(estimate ? "estimation on" : "estimation off");
    if (estimate) {
      EXPECT_GT(held_ticks, 100);
      EXPECT_LT(held_ticks, 1000) << "weighed within a second";
      EXPECT_EQ(rig.out.payload.source, control::PayloadSource::kEstimate);
      EXPECT_NEAR(rig.out.payload.payload.mass_kg, 185.0, 3.7);
      RecordProperty("weighed_kg", std::to_string(rig.out.payload.payload.mass_kg));
      EXPECT_FALSE(rig.out.payload.overload) << "185 kg is 1.16x rated: under 1.2x";
    } else {
      EXPECT_EQ(held_ticks, 0);
      EXPECT_EQ(rig.out.payload.payload.mass_kg, 159.0);
    }
    const double sag = std::fabs(rig.plant.q[1] - target[1]) + std::fabs(rig.plant.q[2] - target[2]);
    (estimate ? sag_on : sag_off) = sag;
  }
  // Believing 159 kg, PD sags by the unbelieved 26 kg's torque over kp; compensating
  // the load the boom really carries leaves what the estimate's error makes.
  RecordProperty("sag_estimated_rad", std::to_string(sag_on));
  RecordProperty("sag_believing_rated_rad", std::to_string(sag_off));
  EXPECT_GT(sag_off, 0.005);
  EXPECT_LT(sag_on, 0.25 * sag_off);
}

// The bucket on its lower stop, the platform level (q_bucket = -(q_lower + q_upper)),
// and between.
std::string bucket_case_name(const ::testing::TestParamInfo<double>& info) {
  static const char* const kNames[] = {"BucketOnItsStop", "PlatformLevel", "BucketBetween"};
  return kNames[info.index];
}
INSTANTIATE_TEST_SUITE_P(Executive, WeighsOnValves, ::testing::Values(-1.3264502315156903, -0.8, -0.4),
                         bucket_case_name);

TEST(Executive, OverloadRefusesMarginReducingSetPointsAndLetsTheLoadIn) {
  PayloadRig rig(450.0, true);
  rig.plant.q = pose(M_PI / 2, 0.6, 0.2, 0.0, 0.0);
  for (int k = 0; k < 1500; ++k) rig.tick_with_efforts();
  ASSERT_EQ(rig.out.fault.state, control::SystemState::kRun);
  ASSERT_TRUE(rig.out.payload.overload) << rig.out.payload.payload.mass_kg;
  const std::uint32_t refused = rig.out.counters.set_points_refused;
  rig.command(pose(M_PI / 2, 0.0, 0.0, 1.0, 0.0), 0.0);  // lower and extend over the side
  rig.tick_with_efforts();
  EXPECT_EQ(rig.out.counters.set_points_refused, refused + 1);
  EXPECT_EQ(rig.out.counters.overload_refused_set_points, 1U);
  rig.command(pose(M_PI / 2, 0.9, 0.2, 0.0, 0.0), 0.0);  // raise: the load comes in
  rig.tick_with_efforts();
  EXPECT_EQ(rig.out.counters.set_points_refused, refused + 1);
  EXPECT_EQ(rig.out.counters.overload_refused_set_points, 1U);
  const double margin_before = rig.out.margin;
  // 2.8x the rated load on the PD law's gains: the boom swings about the set point
  // (0.04 rad, a period of about 4 s) before it settles.
  for (int k = 0; k < 8000; ++k) rig.tick_with_efforts();
  EXPECT_NEAR(rig.plant.q[1], 0.9, 0.01) << "believed " << rig.out.payload.payload.mass_kg << " kg";
  EXPECT_GT(rig.out.margin, margin_before);
}

// kHold means one thing on both sides of the bus: the load-holding valves lock the
// joints and efforts are ignored (docs/can.md, JointCommands). So the ECU sends zero
// efforts in kHold, in HOLD (stale input) and in FAULT alike, at a pose where gravity
// compensation is tens of kN m.
TEST(Executive, HoldAndFaultSendModeHoldWithZeroEfforts) {
  Rig rig;
  rig.plant.q = pose(0.3, 0.5, 0.3, 0.2, -0.1);
  rig.run_until_running();
  ASSERT_GT(rig.out.command.effort.cwiseAbs().maxCoeff(), 1e4) << "tracking holds the boom up by effort";
  int hold_ticks = 0;
  int fault_ticks = 0;
  for (int k = 0; k < 20000 && fault_ticks < 10; ++k) {
    rig.tick(false);
    const control::SystemState st = rig.out.fault.state;
    if (st == control::SystemState::kRun) continue;
    ASSERT_TRUE(st == control::SystemState::kHold || st == control::SystemState::kFault);
    hold_ticks += st == control::SystemState::kHold ? 1 : 0;
    fault_ticks += st == control::SystemState::kFault ? 1 : 0;
    ASSERT_EQ(rig.out.mode, control::ActuatorMode::kHold) << "tick " << k;
    ASSERT_EQ(rig.out.command.effort, (VecN<double, 5>::Zero())) << "tick " << k;
  }
  EXPECT_GT(hold_ticks, 0);
  EXPECT_EQ(fault_ticks, 10);
}

TEST(Executive, StepWithoutAnAcceptedConfigurationReturnsNotConfiguredAndTheSafeOutput) {
  ecu::Executive<double, 5> never;
  ecu::TickInput<double, 5> in;
  ecu::TickOutput<double, 5> out;
  out.mode = control::ActuatorMode::kEffort;
  out.command.effort.setConstant(1234.0);
  EXPECT_EQ(never.step(in, out), ecu::ExecutiveStatus::kNotConfigured);
  EXPECT_EQ(out.mode, control::ActuatorMode::kDisabled);
  EXPECT_EQ(out.command.effort, (VecN<double, 5>::Zero()));
  EXPECT_STREQ(ecu::to_string(ecu::ExecutiveStatus::kNotConfigured), "not configured");

  // A configuration refused after an accepted one: unconfigured again, not half-configured.
  Rig rig;
  rig.tick();
  ecu::ExecutiveConfig<double, 5> bad = rig.ecfg;
  bad.dt_s = 0.0;
  EXPECT_EQ(rig.exec.configure(rig.boom, rig.truck, bad), ecu::ExecutiveConfigError::kBadDt);
  rig.out.mode = control::ActuatorMode::kEffort;
  EXPECT_EQ(rig.exec.step(rig.in, rig.out), ecu::ExecutiveStatus::kNotConfigured);
  EXPECT_EQ(rig.out.mode, control::ActuatorMode::kDisabled);
  EXPECT_EQ(rig.exec.configure(rig.boom, rig.truck, rig.ecfg), ecu::ExecutiveConfigError::kOk);
  EXPECT_EQ(rig.exec.step(rig.in, rig.out), ecu::ExecutiveStatus::kOk);
}

}  // namespace
}  // namespace boomrt::test
