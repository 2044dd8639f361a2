#pragma once
// The force and moment that the boom exerts on the truck.
//   mount wrench: about frame 0's origin, frame 0 axes (paper eqs 46-51):
//     f_B = -0R1 f_1,   M_B = -(0R1 n_1) - p_01 x (0R1 f_1)
//   CG wrench: moved to the truck's sprung-mass CG, truck axes, with the mount's
//   full 3-D offset and yaw:  F = R_mount f_B,  M = R_mount M_B + r_mount x F.
#include "boomrt/core/data.hpp"
#include "boomrt/core/model.hpp"

namespace boomrt {

// Needs rnea() first (it reads the wrench on link 1 from data).
template <typename S, int N>
Wrench<S> mount_wrench(const Data<S, N>& data) {
  const Vec3<S>& f1 = data.base_force_N;
  Wrench<S> w;
  w.force_N = -f1;
  w.moment_Nm = -data.base_moment_Nm - data.p[0].cross(f1);
  return w;
}

template <typename S, int N>
Wrench<S> cg_wrench(const Model<S, N>& model, const Wrench<S>& mount) {
  Wrench<S> w;
  w.force_N = model.R_mount * mount.force_N;
  w.moment_Nm = model.R_mount * mount.moment_Nm + model.mount_position_m.cross(w.force_N);
  return w;
}

}  // namespace boomrt
