// Explicit instantiations of the boom algorithms for the joint counts and scalars
// boomrt ships: the paper's 4-joint boom and the default 5-joint boom in double,
// and the 5-joint boom in float for single-precision microcontrollers. They put the
// code in the core library's object files, where the no-heap symbol check reads it.
#include "boomrt/dynamics/boom.hpp"

namespace boomrt {

#define BOOMRT_INSTANTIATE_BOOM(S, N)                                                          \
  template ModelStatus build_model<S, N>(const ModelParams<S, N>&, Model<S, N>&);              \
  template void forward_kinematics<S, N>(const Model<S, N>&, Data<S, N>&, const VecN<S, N>&);  \
  template const VecN<S, N>& rnea<S, N>(const Model<S, N>&, Data<S, N>&, const VecN<S, N>&,    \
                                        const VecN<S, N>&, const VecN<S, N>&,                  \
                                        const BaseMotion<S>&);                                 \
  template Wrench<S> mount_wrench<S, N>(const Data<S, N>&);                                    \
  template Wrench<S> cg_wrench<S, N>(const Model<S, N>&, const Wrench<S>&);                    \
  template const MatN<S, N>& mass_matrix<S, N>(const Model<S, N>&, Data<S, N>&,                \
                                               const VecN<S, N>&);                             \
  template const MatN<S, N>& coriolis_matrix<S, N>(const Model<S, N>&, Data<S, N>&,            \
                                                   const VecN<S, N>&, const VecN<S, N>&);      \
  template DynamicsStatus forward_dynamics<S, N>(const Model<S, N>&, Data<S, N>&,              \
                                                 const VecN<S, N>&, const VecN<S, N>&,         \
                                                 const VecN<S, N>&, const BaseMotion<S>&);     \
  template S kinetic_energy<S, N>(const Model<S, N>&, Data<S, N>&, const VecN<S, N>&,          \
                                  const VecN<S, N>&);                                          \
  template S potential_energy<S, N>(const Model<S, N>&, Data<S, N>&, const VecN<S, N>&,        \
                                    const Vec3<S>&);

BOOMRT_INSTANTIATE_BOOM(double, 4)
BOOMRT_INSTANTIATE_BOOM(double, 5)
BOOMRT_INSTANTIATE_BOOM(float, 5)

#undef BOOMRT_INSTANTIATE_BOOM

}  // namespace boomrt
