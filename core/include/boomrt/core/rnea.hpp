#pragma once
// Recursive Newton-Euler inverse dynamics (Craig, Introduction to Robotics, ch. 6):
// an outward pass for each link's velocity and acceleration, an inward pass for the
// force and moment each link's parent exerts on it. Written for Craig's modified
// D-H frames, with a moving base and gravity in any direction.
#include <array>
#include <cstddef>

#include "boomrt/core/base_motion.hpp"
#include "boomrt/core/data.hpp"
#include "boomrt/core/joint_rotation.hpp"
#include "boomrt/core/kinematics.hpp"
#include "boomrt/core/model.hpp"

namespace boomrt {
namespace detail {

// The RNE loop works on plain scalar triples: for 3-vectors this gives the compiler
// straight-line code without the packet shuffles of Eigen's partial vectorisation.
template <typename S>
struct V3 {
  S x, y, z;
};
template <typename S>
inline V3<S> v3(const Vec3<S>& v) { return {v.x(), v.y(), v.z()}; }
template <typename S>
inline void store(Vec3<S>& out, const V3<S>& v) { out << v.x, v.y, v.z; }
template <typename S>
inline V3<S> operator+(const V3<S>& a, const V3<S>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <typename S>
inline V3<S> operator*(S k, const V3<S>& a) { return {k * a.x, k * a.y, k * a.z}; }
template <typename S>
inline V3<S> cross(const V3<S>& a, const V3<S>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// Symmetric inertia [xx, yy, zz, xy, xz, yz] times v.
template <typename S>
inline V3<S> sym_mul(const std::array<S, 6>& I, const V3<S>& v) {
  return {I[0] * v.x + I[3] * v.y + I[4] * v.z, I[3] * v.x + I[1] * v.y + I[5] * v.z,
          I[4] * v.x + I[5] * v.y + I[2] * v.z};
}

// R^T v and R v for R = RotX(alpha) RotZ(phi), specialised on the twist.
template <AlphaKind K, typename S>
inline V3<S> to_child(S ca, S sa, S c, S s, const V3<S>& v) {
  V3<S> u;
  if constexpr (K == AlphaKind::kZero) {
    u = v;
  } else if constexpr (K == AlphaKind::kPlusHalfPi) {
    u = {v.x, v.z, -v.y};
  } else if constexpr (K == AlphaKind::kMinusHalfPi) {
    u = {v.x, -v.z, v.y};
  } else {
    u = {v.x, ca * v.y + sa * v.z, ca * v.z - sa * v.y};
  }
  return {c * u.x + s * u.y, c * u.y - s * u.x, u.z};
}
template <AlphaKind K, typename S>
inline V3<S> to_parent(S ca, S sa, S c, S s, const V3<S>& v) {
  const V3<S> u{c * v.x - s * v.y, s * v.x + c * v.y, v.z};
  if constexpr (K == AlphaKind::kZero) {
    return u;
  } else if constexpr (K == AlphaKind::kPlusHalfPi) {
    return {u.x, -u.z, u.y};
  } else if constexpr (K == AlphaKind::kMinusHalfPi) {
    return {u.x, u.z, -u.y};
  } else {
    return {u.x, ca * u.y - sa * u.z, sa * u.y + ca * u.z};
  }
}

// Products with vectors known (from the model) to lie on the x axis: a x (px, 0, 0)
// and (hx, 0, 0) x b. Floating point cannot drop a multiplication by zero on its own.
template <typename S>
inline V3<S> cross_x(const V3<S>& a, S px) { return {S(0), a.z * px, -a.y * px}; }
template <typename S>
inline V3<S> x_cross(S hx, const V3<S>& b) { return {S(0), -hx * b.z, hx * b.y}; }
template <typename S>
inline V3<S> diag_mul(const std::array<S, 6>& I, const V3<S>& v) { return {I[0] * v.x, I[1] * v.y, I[2] * v.z}; }

// Outward step for link i: carries (w, wd, vd) from frame i-1 into frame i and
// stores the link's inertial wrench about frame i's origin. kAxialOffset: frame i's
// origin lies on x_{i-1} (p = (px, 0, 0)); kAxialBody: the body's centre of mass lies
// on x_i and its inertia about the origin is diagonal (a boom section).
template <AlphaKind K, bool kAxialOffset, bool kAxialBody, typename S, int N>
inline void outward(const Model<S, N>& model, Data<S, N>& data, std::size_t i, S qd, S qdd, V3<S>& w,
                    V3<S>& wd, V3<S>& vd) {
  const S ca = model.cos_alpha[i], sa = model.sin_alpha[i];
  const S c = data.cos_phi[i], s = data.sin_phi[i];
  const V3<S> p = v3(data.p[i]);
  // Acceleration of frame i's origin, still in the parent's axes.
  V3<S> vd_parent;
  if constexpr (kAxialOffset) {
    vd_parent = cross_x(wd, p.x) + cross(w, cross_x(w, p.x)) + vd;
  } else {
    vd_parent = cross(wd, p) + cross(w, cross(w, p)) + vd;
  }
  const V3<S> w_in = to_child<K>(ca, sa, c, s, w);
  const V3<S> wd_in = to_child<K>(ca, sa, c, s, wd);
  vd = to_child<K>(ca, sa, c, s, vd_parent);
  w = w_in;
  wd = wd_in;
  if (model.type[i] == JointType::kRevolute) {
    // w_in x (qd z) and the joint's own rates, written out: the joint axis is z.
    w.z += qd;
    wd.x += w_in.y * qd;
    wd.y -= w_in.x * qd;
    wd.z += qdd;
  } else {
    const V3<S> u = v3(model.axis[i]);
    vd = vd + (S(2) * qd) * cross(w, u) + qdd * u;
  }
  // Newton-Euler about frame i's origin using the body's first moment h = m c:
  //   F = m vd + wd x h + w x (w x h),  N = I_o wd + w x I_o w + h x vd.
  const std::array<S, 6>& Io = model.inertia_origin_sym[i];
  const S m = model.mass_kg[i];
  if constexpr (kAxialBody) {
    const S hx = model.first_moment_kgm[i].x();
    store(data.force[i], m * vd + cross_x(wd, hx) + cross(w, cross_x(w, hx)));
    store(data.moment[i], diag_mul(Io, wd) + cross(w, diag_mul(Io, w)) + x_cross(hx, vd));
  } else {
    const V3<S> h = v3(model.first_moment_kgm[i]);
    store(data.force[i], m * vd + cross(wd, h) + cross(w, cross(w, h)));
    store(data.moment[i], sym_mul(Io, wd) + cross(w, sym_mul(Io, w)) + cross(h, vd));
  }
}

template <AlphaKind K, typename S, int N>
inline void outward_shaped(const Model<S, N>& model, Data<S, N>& data, std::size_t i, S qd, S qdd,
                           V3<S>& w, V3<S>& wd, V3<S>& vd) {
  if (model.axial_offset[i]) {
    if (model.axial_body[i]) {
      outward<K, true, true>(model, data, i, qd, qdd, w, wd, vd);
    } else {
      outward<K, true, false>(model, data, i, qd, qdd, w, wd, vd);
    }
  } else if (model.axial_body[i]) {
    outward<K, false, true>(model, data, i, qd, qdd, w, wd, vd);
  } else {
    outward<K, false, false>(model, data, i, qd, qdd, w, wd, vd);
  }
}

// Inward step: adds link i's joint wrench, moved into frame i-1, to link i-1's.
template <AlphaKind K, bool kAxialOffset, typename S, int N>
inline void inward(const Model<S, N>& model, Data<S, N>& data, std::size_t i) {
  const S ca = model.cos_alpha[i], sa = model.sin_alpha[i];
  const S c = data.cos_phi[i], s = data.sin_phi[i];
  const V3<S> f = to_parent<K>(ca, sa, c, s, v3(data.force[i]));
  V3<S> n = to_parent<K>(ca, sa, c, s, v3(data.moment[i]));
  if constexpr (kAxialOffset) {
    n = n + x_cross(data.p[i].x(), f);
  } else {
    n = n + cross(v3(data.p[i]), f);
  }
  store(data.force[i - 1], v3(data.force[i - 1]) + f);
  store(data.moment[i - 1], v3(data.moment[i - 1]) + n);
}

template <AlphaKind K, typename S, int N>
inline void inward_shaped(const Model<S, N>& model, Data<S, N>& data, std::size_t i) {
  if (model.axial_offset[i]) {
    inward<K, true>(model, data, i);
  } else {
    inward<K, false>(model, data, i);
  }
}

template <typename S, int N>
inline V3<S> base_to_parent(const Model<S, N>& model, const Data<S, N>& data, const Vec3<S>& v) {
  const S ca = model.cos_alpha[0], sa = model.sin_alpha[0], c = data.cos_phi[0], s = data.sin_phi[0];
  switch (model.alpha_kind[0]) {
    case AlphaKind::kZero: return to_parent<AlphaKind::kZero>(ca, sa, c, s, v3(v));
    case AlphaKind::kPlusHalfPi: return to_parent<AlphaKind::kPlusHalfPi>(ca, sa, c, s, v3(v));
    case AlphaKind::kMinusHalfPi: return to_parent<AlphaKind::kMinusHalfPi>(ca, sa, c, s, v3(v));
    default: return to_parent<AlphaKind::kGeneral>(ca, sa, c, s, v3(v));
  }
}

// RNE over joint angles already in data (update_joint_angles at the same q).
template <typename S, int N>
void rnea_passes(const Model<S, N>& model, Data<S, N>& data, const VecN<S, N>& qd,
                 const VecN<S, N>& qdd, const BaseMotion<S>& base) {
  // Gravity enters as an upward acceleration of the base (Craig 6.7).
  V3<S> w = v3(base.omega_radps);
  V3<S> wd = v3(base.omega_dot_radps2);
  V3<S> vd = v3(Vec3<S>(base.accel_mps2 - base.gravity_mps2));
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    switch (model.alpha_kind[i]) {
      case AlphaKind::kZero: outward_shaped<AlphaKind::kZero>(model, data, i, qd[k], qdd[k], w, wd, vd); break;
      case AlphaKind::kPlusHalfPi: outward_shaped<AlphaKind::kPlusHalfPi>(model, data, i, qd[k], qdd[k], w, wd, vd); break;
      case AlphaKind::kMinusHalfPi: outward_shaped<AlphaKind::kMinusHalfPi>(model, data, i, qd[k], qdd[k], w, wd, vd); break;
      default: outward_shaped<AlphaKind::kGeneral>(model, data, i, qd[k], qdd[k], w, wd, vd); break;
    }
  }
  for (std::size_t i = static_cast<std::size_t>(N) - 1; i > 0; --i) {
    switch (model.alpha_kind[i]) {
      case AlphaKind::kZero: inward_shaped<AlphaKind::kZero>(model, data, i); break;
      case AlphaKind::kPlusHalfPi: inward_shaped<AlphaKind::kPlusHalfPi>(model, data, i); break;
      case AlphaKind::kMinusHalfPi: inward_shaped<AlphaKind::kMinusHalfPi>(model, data, i); break;
      default: inward_shaped<AlphaKind::kGeneral>(model, data, i); break;
    }
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    data.tau[k] = model.type[i] == JointType::kRevolute ? data.moment[i].z()
                                                         : data.force[i].dot(model.axis[i]);
  }
  // The base's wrench on link 1, in frame 0 axes, for mount_wrench().
  store(data.base_force_N, base_to_parent(model, data, data.force[0]));
  store(data.base_moment_Nm, base_to_parent(model, data, data.moment[0]));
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
