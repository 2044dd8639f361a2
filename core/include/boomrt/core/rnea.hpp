#pragma once
// Recursive Newton-Euler inverse dynamics (Craig, Introduction to Robotics, ch. 6):
// an outward pass for each link's velocity and acceleration, an inward pass for the
// force and moment each link's parent exerts on it. Written for Craig's modified
// D-H frames, with a moving base and gravity in any direction.
#include <cstddef>

#include "boomrt/core/base_motion.hpp"
#include "boomrt/core/data.hpp"
#include "boomrt/core/joint_rotation.hpp"
#include "boomrt/core/kinematics.hpp"
#include "boomrt/core/model.hpp"

namespace boomrt {
namespace detail {

// RNE over transforms already in data (update_joint_transforms at the same q).
template <typename S, int N>
void rnea_passes(const Model<S, N>& model, Data<S, N>& data, const VecN<S, N>& qd,
                 const VecN<S, N>& qdd, const BaseMotion<S>& base) {
  // Gravity enters as an upward acceleration of the base (Craig 6.7).
  Vec3<S> w = base.omega_radps;
  Vec3<S> wd = base.omega_dot_radps2;
  Vec3<S> vd = base.accel_mps2 - base.gravity_mps2;
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    const AlphaKind kind = model.alpha_kind[i];
    const S ca = model.cos_alpha[i], sa = model.sin_alpha[i];
    const S c = data.cos_phi[i], s = data.sin_phi[i];
    const Vec3<S>& p = data.p[i];
    // Acceleration of frame i's origin, still in the parent's axes.
    const Vec3<S> vd_parent = wd.cross(p) + w.cross(w.cross(p)) + vd;
    const Vec3<S> w_in = rotate_to_child(kind, ca, sa, c, s, w);
    const Vec3<S> wd_in = rotate_to_child(kind, ca, sa, c, s, wd);
    vd = rotate_to_child(kind, ca, sa, c, s, vd_parent);
    if (model.type[i] == JointType::kRevolute) {
      // w_in x (qd z) and the joint's own rates, written out: the joint axis is z.
      w = w_in;
      w.z() += qd[k];
      wd = wd_in;
      wd.x() += w_in.y() * qd[k];
      wd.y() -= w_in.x() * qd[k];
      wd.z() += qdd[k];
    } else {
      const Vec3<S>& u = model.axis[i];
      w = w_in;
      wd = wd_in;
      vd += S(2) * w.cross(qd[k] * u) + qdd[k] * u;
    }
    // Newton-Euler about frame i's origin using the body's first moment h = m c:
    //   F = m vd + wd x h + w x (w x h),  N = I_o wd + w x I_o w + h x vd.
    const Vec3<S>& h = model.first_moment_kgm[i];
    const Mat3<S>& Io = model.inertia_origin_kgm2[i];
    data.omega[i] = w;
    data.omega_dot[i] = wd;
    data.accel[i] = vd;
    data.force[i] = model.mass_kg[i] * vd + wd.cross(h) + w.cross(w.cross(h));
    data.moment[i] = Io * wd + w.cross(Io * w) + h.cross(vd);
  }
  // Inward: add each child's wrench, moved into the parent's frame and origin.
  for (std::size_t i = static_cast<std::size_t>(N) - 1; i > 0; --i) {
    const AlphaKind kind = model.alpha_kind[i];
    const S ca = model.cos_alpha[i], sa = model.sin_alpha[i];
    const S c = data.cos_phi[i], s = data.sin_phi[i];
    const Vec3<S> f_child = rotate_to_parent(kind, ca, sa, c, s, data.force[i]);
    data.force[i - 1] += f_child;
    data.moment[i - 1] += rotate_to_parent(kind, ca, sa, c, s, data.moment[i]) + data.p[i].cross(f_child);
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    data.tau[k] = model.type[i] == JointType::kRevolute ? data.moment[i].z()
                                                         : data.force[i].dot(model.axis[i]);
  }
  // The base's wrench on link 1, in frame 0 axes, for mount_wrench().
  const S c0 = data.cos_phi[0], s0 = data.sin_phi[0];
  data.base_force_N = rotate_to_parent(model.alpha_kind[0], model.cos_alpha[0], model.sin_alpha[0], c0, s0,
                                       data.force[0]);
  data.base_moment_Nm = rotate_to_parent(model.alpha_kind[0], model.cos_alpha[0], model.sin_alpha[0], c0, s0,
                                         data.moment[0]);
}

}  // namespace detail

// Joint forces for (q, qd, qdd) with the base moving as `base`. Also leaves every
// link's velocity, acceleration and joint wrench in data (mount_wrench uses them).
template <typename S, int N>
const VecN<S, N>& rnea(const Model<S, N>& model, Data<S, N>& data, const VecN<S, N>& q,
                       const VecN<S, N>& qd, const VecN<S, N>& qdd, const BaseMotion<S>& base) {
  update_joint_angles(model, data, q);
  detail::rnea_passes(model, data, qd, qdd, base);
  return data.tau;
}

// Fixed base, gravity along -z0 (the paper's case).
template <typename S, int N>
const VecN<S, N>& rnea(const Model<S, N>& model, Data<S, N>& data, const VecN<S, N>& q,
                       const VecN<S, N>& qd, const VecN<S, N>& qdd) {
  return rnea(model, data, q, qd, qdd, BaseMotion<S>::fixed(model.gravity_mps2));
}

// g(q): the joint forces that hold the boom still against gravity.
template <typename S, int N>
const VecN<S, N>& gravity_torques(const Model<S, N>& model, Data<S, N>& data,
                                  const VecN<S, N>& q, const Vec3<S>& gravity_frame0) {
  BaseMotion<S> base;
  base.gravity_mps2 = gravity_frame0;
  const VecN<S, N> zero = VecN<S, N>::Zero();
  return rnea(model, data, q, zero, zero, base);
}

template <typename S, int N>
const VecN<S, N>& gravity_torques(const Model<S, N>& model, Data<S, N>& data,
                                  const VecN<S, N>& q) {
  return gravity_torques(model, data, q, Vec3<S>(S(0), S(0), -model.gravity_mps2));
}

// C(q, qd) qd: the Coriolis and centrifugal joint forces, fixed base, no gravity.
template <typename S, int N>
const VecN<S, N>& coriolis_torques(const Model<S, N>& model, Data<S, N>& data,
                                   const VecN<S, N>& q, const VecN<S, N>& qd) {
  BaseMotion<S> base;
  base.gravity_mps2.setZero();
  return rnea(model, data, q, qd, VecN<S, N>(VecN<S, N>::Zero()), base);
}

}  // namespace boomrt
