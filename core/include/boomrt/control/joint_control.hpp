#pragma once
// Joint control laws. Each returns the requested joint efforts (torque for a revolute
// joint [N m], force for a prismatic one [N]); saturate_effort() clips them.
//
//   PD (the paper's eq 55, sign corrected):  tau = Kp (q_ref - q) + Kd (qd_ref - qd)
//     With a set point (qd_ref = 0) this is the paper's tau = Kp (q_ref - q) - Kd qd.
//     Gravity is not compensated: at rest the boom settles where Kp e = g(q), an
//     error of about g(q_ref) / Kp per joint.
//   PD + gravity:  tau = Kp (q_ref - q) + Kd (qd_ref - qd) + g(q)
//     g(q) from boomrt::gravity_torques(model, data, q) (caller's, so that it can
//     use the truck's attitude); removes the steady-state error.
//   Computed torque:  tau = M(q) (qdd_ref + Kp' e + Kd' edot) + h(q, qd)
//     evaluated as ONE recursive Newton-Euler pass, rnea(q, qd, a_cmd) = M a_cmd + h,
//     with a_cmd = qdd_ref + Kp' e + Kd' edot. Kp' [1/s^2] and Kd' [1/s] are per-joint
//     acceleration gains (Kp' = wn^2, Kd' = 2 zeta wn): the error dynamics decouple to
//     e'' + Kd' e' + Kp' e = 0 when the model matches the plant.
#include "boomrt/control/joint_mask.hpp"
#include "boomrt/dynamics/base_motion.hpp"
#include "boomrt/dynamics/data.hpp"
#include "boomrt/dynamics/model.hpp"
#include "boomrt/dynamics/rnea.hpp"
#include "boomrt/dynamics/types.hpp"

namespace boomrt::control {

// Torque gains of the independent-joint PD: Kp [N m/rad or N/m], Kd [N m s/rad or N s/m].
template <typename S, int N>
struct PdGains {
  VecN<S, N> kp = VecN<S, N>::Zero();
  VecN<S, N> kd = VecN<S, N>::Zero();
};

// The computed-torque error dynamics' natural frequency [rad/s] when none is stated.
constexpr double kDefaultComputedTorqueWn = 6.0;

// Acceleration gains of computed-torque control.
template <typename S, int N>
struct ComputedTorqueGains {
  VecN<S, N> kp_per_s2 = VecN<S, N>::Zero();
  VecN<S, N> kd_per_s = VecN<S, N>::Zero();

  // Critically damped (zeta = 1) error dynamics with natural frequency wn_radps.
  static ComputedTorqueGains critically_damped(S wn_radps) {
    ComputedTorqueGains g;
    g.kp_per_s2.setConstant(wn_radps * wn_radps);
    g.kd_per_s.setConstant(S(2) * wn_radps);
    return g;
  }
};

template <typename S, int N>
VecN<S, N> pd_effort(const PdGains<S, N>& g, const VecN<S, N>& q_ref, const VecN<S, N>& qd_ref,
                     const VecN<S, N>& q, const VecN<S, N>& qd) {
  return g.kp.cwiseProduct(q_ref - q) + g.kd.cwiseProduct(qd_ref - qd);
}

template <typename S, int N>
VecN<S, N> pd_gravity_effort(const PdGains<S, N>& g, const VecN<S, N>& q_ref,
                             const VecN<S, N>& qd_ref, const VecN<S, N>& q,
                             const VecN<S, N>& qd, const VecN<S, N>& gravity_effort) {
  return pd_effort(g, q_ref, qd_ref, q, qd) + gravity_effort;
}

// Uses data as RNE's workspace (one pass); `base` carries gravity and base motion.
template <typename S, int N>
VecN<S, N> computed_torque_effort(const ComputedTorqueGains<S, N>& g, const Model<S, N>& model,
                                  Data<S, N>& data, const VecN<S, N>& q_ref,
                                  const VecN<S, N>& qd_ref, const VecN<S, N>& qdd_ref,
                                  const VecN<S, N>& q, const VecN<S, N>& qd,
                                  const BaseMotion<S>& base) {
  const VecN<S, N> a_cmd =
      qdd_ref + g.kp_per_s2.cwiseProduct(q_ref - q) + g.kd_per_s.cwiseProduct(qd_ref - qd);
  return rnea(model, data, q, qd, a_cmd, base);
}

template <typename S, int N>
VecN<S, N> computed_torque_effort(const ComputedTorqueGains<S, N>& g, const Model<S, N>& model,
                                  Data<S, N>& data, const VecN<S, N>& q_ref,
                                  const VecN<S, N>& qd_ref, const VecN<S, N>& qdd_ref,
                                  const VecN<S, N>& q, const VecN<S, N>& qd) {
  return computed_torque_effort(g, model, data, q_ref, qd_ref, qdd_ref, q, qd,
                                BaseMotion<S>::fixed(model.gravity_mps2));
}

}  // namespace boomrt::control
