#pragma once
// Closed loops for the control tests: the paper's boom as the plant (RK4 over the
// core forward dynamics, effort held for one 1 ms tick), one of the control laws,
// optionally the estimator on quantised position samples and the reference generator.
#include <cmath>

#include "boomrt/control/default_gains.hpp"
#include "boomrt/control/effort_saturation.hpp"
#include "boomrt/control/joint_control.hpp"
#include "boomrt/control/joint_estimator.hpp"
#include "boomrt/control/reference_generator.hpp"
#include "boom_plant.hpp"
#include "shipped_machines.hpp"

namespace boomrt::test {

enum class Law { kPd, kPdGravity, kComputedTorque };

struct LoopOptions {
  Law law = Law::kPdGravity;
  bool use_estimator = false;      // else the controller sees the true q, qd
  double estimator_bandwidth_hz = 20.0;
  double quantisation_rad = 1e-5;  // applied to the estimator's samples
  bool use_reference = false;      // else a step set point (the paper's)
  double move_time_s = 4.0;
  double seconds = 15.0;
  double settle_band_rad = 0.0;    // settling: all |e| <= band from then on
  double effort_max = 1e9;         // [N m]
  double ct_wn_radps = 4.0;
  control::PdGains<double, 4> pd = control::paper_pd_gains<double>();
};

struct LoopResult {
  VecN<double, 4> q_final = VecN<double, 4>::Zero();
  VecN<double, 4> qd_final = VecN<double, 4>::Zero();
  double settle_time_s = -1.0;       // last time any |q - q_set| exceeded the band
  double max_tracking_error = 0.0;   // max |q - q_ref| over the run (reference mode)
  double max_abs_effort = 0.0;
  unsigned saturated_ticks = 0;
};

inline LoopResult run_loop(const VecN<double, 4>& q_start, const VecN<double, 4>& q_set,
                           const LoopOptions& opt) {
  constexpr double dt = 1e-3;
  Model<double, 4> model;
  build_model(paper_boom_params(), model);
  BoomPlant<4> plant;
  plant.model = &model;
  plant.base = BaseMotion<double>::fixed(model.gravity_mps2);
  plant.q = q_start;
  Data<double, 4> ctrl_data;
  const control::PdGains<double, 4>& pd = opt.pd;
  const auto ct = control::ComputedTorqueGains<double, 4>::critically_damped(opt.ct_wn_radps);
  control::JointEstimator<double, 4> est;
  control::EstimatorConfig<double, 4> ecfg;
  ecfg.bandwidth_hz.setConstant(opt.estimator_bandwidth_hz);
  est.configure(ecfg);
  control::ReferenceGenerator<double, 4> ref;
  control::ReferenceLimits<double, 4> lim;
  lim.q_min.setConstant(-7.0);
  lim.q_max.setConstant(7.0);
  lim.qd_max.setConstant(1.0);
  lim.qdd_max.setConstant(1.0);
  ref.configure(lim);
  ref.reset(q_start);
  if (opt.use_reference) ref.command(q_set, opt.move_time_s);
  control::EffortCounters ec;
  const VecN<double, 4> effort_max = VecN<double, 4>::Constant(opt.effort_max);

  LoopResult res;
  const int ticks = static_cast<int>(opt.seconds / dt + 0.5);
  for (int k = 0; k < ticks; ++k) {
    VecN<double, 4> q = plant.q, qd = plant.qd;
    if (opt.use_estimator) {
      VecN<double, 4> y;
      for (int i = 0; i < 4; ++i) {
        y[i] = opt.quantisation_rad * std::round(plant.q[i] / opt.quantisation_rad);
      }
      est.step(y, control::all_joints<4>(), dt);
      q = est.state().q;
      qd = est.state().qd;
    }
    VecN<double, 4> q_ref = q_set, qd_ref = VecN<double, 4>::Zero(), qdd_ref = VecN<double, 4>::Zero();
    if (opt.use_reference) {
      const auto& s = ref.step(dt);
      q_ref = s.q;
      qd_ref = s.qd;
      qdd_ref = s.qdd;
    }
    VecN<double, 4> tau = VecN<double, 4>::Zero();
    switch (opt.law) {
      case Law::kPd: tau = control::pd_effort(pd, q_ref, qd_ref, q, qd); break;
      case Law::kPdGravity:
        tau = control::pd_gravity_effort(pd, q_ref, qd_ref, q, qd,
                                         gravity_torques(model, ctrl_data, q));
        break;
      case Law::kComputedTorque:
        tau = control::computed_torque_effort(ct, model, ctrl_data, q_ref, qd_ref, qdd_ref, q, qd);
        break;
    }
    const auto cmd = control::saturate_effort(tau, effort_max, ec);
    res.max_abs_effort = std::fmax(res.max_abs_effort, cmd.effort.cwiseAbs().maxCoeff());
    plant.step(cmd.effort, dt);
    const double t = (k + 1) * dt;
    if (opt.use_reference) {
      res.max_tracking_error = std::fmax(res.max_tracking_error, (plant.q - q_ref).cwiseAbs().maxCoeff());
    }
    if (opt.settle_band_rad > 0 && (plant.q - q_set).cwiseAbs().maxCoeff() > opt.settle_band_rad) {
      res.settle_time_s = t;
    }
  }
  res.q_final = plant.q;
  res.qd_final = plant.qd;
  res.saturated_ticks = ec.saturated_ticks;
  return res;
}

// The paper's two simulations.
inline VecN<double, 4> sim1_start() { return VecN<double, 4>(0.0, 0.261799, 0.0, 0.0); }
inline VecN<double, 4> sim1_set() { return VecN<double, 4>(1.0472, 0.261799, 0.0, 0.0); }
inline VecN<double, 4> sim2_start() { return VecN<double, 4>(0.785398, 0.261799, 0.0, 0.0); }
inline VecN<double, 4> sim2_set() { return VecN<double, 4>(0.785398, 0.261799, 0.523599, 0.0); }

}  // namespace boomrt::test
