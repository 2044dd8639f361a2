#pragma once
// Everything about the boom's dynamics in one include.
#include "boomrt/dynamics/base_motion.hpp"
#include "boomrt/dynamics/base_wrench.hpp"
#include "boomrt/dynamics/coriolis.hpp"
#include "boomrt/dynamics/crba.hpp"
#include "boomrt/dynamics/data.hpp"
#include "boomrt/dynamics/energy.hpp"
#include "boomrt/dynamics/forward_dynamics.hpp"
#include "boomrt/dynamics/kinematics.hpp"
#include "boomrt/dynamics/model.hpp"
#include "boomrt/dynamics/payload_regressor.hpp"
#include "boomrt/dynamics/rnea.hpp"

namespace boomrt {

// The boom algorithms for the joint counts and scalars boomrt ships: the paper's 4-joint
// boom and the default 5-joint boom in double, the 5-joint boom in float for
// single-precision microcontrollers. src/dynamics defines them (EXTERN empty); every other
// user sees them declared extern and links that code, so the no-heap symbol check on
// the core archive reads what the executables run.
#define BOOMRT_BOOM_INSTANTIATIONS(EXTERN, S, N)                                               \
  EXTERN template ModelStatus build_model<S, N>(const ModelParams<S, N>&, Model<S, N>&);       \
  EXTERN template void forward_kinematics<S, N>(const Model<S, N>&, Data<S, N>&,               \
                                                const VecN<S, N>&);                            \
  EXTERN template const VecN<S, N>& rnea<S, N>(const Model<S, N>&, Data<S, N>&,                \
                                               const VecN<S, N>&, const VecN<S, N>&,           \
                                               const VecN<S, N>&, const BaseMotion<S>&);       \
  EXTERN template Wrench<S> mount_wrench<S, N>(const Data<S, N>&);                             \
  EXTERN template Wrench<S> cg_wrench<S, N>(const Model<S, N>&, const Wrench<S>&);             \
  EXTERN template const MatN<S, N>& mass_matrix<S, N>(const Model<S, N>&, Data<S, N>&,         \
                                                      const VecN<S, N>&);                      \
  EXTERN template const MatN<S, N>& coriolis_matrix<S, N>(const Model<S, N>&, Data<S, N>&,     \
                                                          const VecN<S, N>&, const VecN<S, N>&); \
  EXTERN template DynamicsStatus forward_dynamics<S, N>(const Model<S, N>&, Data<S, N>&,       \
                                                        const VecN<S, N>&, const VecN<S, N>&,  \
                                                        const VecN<S, N>&, const BaseMotion<S>&); \
  EXTERN template S kinetic_energy<S, N>(const Model<S, N>&, Data<S, N>&, const VecN<S, N>&,   \
                                         const VecN<S, N>&);                                   \
  EXTERN template S potential_energy<S, N>(const Model<S, N>&, Data<S, N>&, const VecN<S, N>&, \
                                           const Vec3<S>&);                                    \
  EXTERN template void payload_regressor<S, N>(const Model<S, N>&, Data<S, N>&,                \
                                               const VecN<S, N>&, const VecN<S, N>&,           \
                                               const VecN<S, N>&, const BaseMotion<S>&,        \
                                               PayloadRegressor<S, N>&);

#define BOOMRT_BOOM_SCALAR_INSTANTIATIONS(EXTERN, S) \
  EXTERN template PayloadInertial<S> point_payload_parameters<S>(S, const Vec3<S>&);

// X(EXTERN, S, N) for every shipped boom, X(EXTERN, S) for every shipped scalar: the
// areas above dynamics instantiate their code for the same set.
#define BOOMRT_FOR_EACH_SHIPPED_BOOM(X, EXTERN) X(EXTERN, double, 4) X(EXTERN, double, 5) X(EXTERN, float, 5)
#define BOOMRT_FOR_EACH_SHIPPED_SCALAR(X, EXTERN) X(EXTERN, double) X(EXTERN, float)

#define BOOMRT_SHIPPED_BOOMS(EXTERN)                                        \
  BOOMRT_FOR_EACH_SHIPPED_BOOM(BOOMRT_BOOM_INSTANTIATIONS, EXTERN)          \
  BOOMRT_FOR_EACH_SHIPPED_SCALAR(BOOMRT_BOOM_SCALAR_INSTANTIATIONS, EXTERN)

BOOMRT_SHIPPED_BOOMS(extern)

}  // namespace boomrt
