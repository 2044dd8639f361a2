#pragma once
// The control blocks in one include: the joint-state estimator, the reference generator,
// the control laws and their saturation, the envelope protection, the payload estimator.
// They are declared extern for the booms boomrt ships (dynamics/boom.hpp) and a float
// 4-joint boom: src/control defines them
// (EXTERN empty) and every other user links that code, so the no-heap symbol check on the
// core archive reads what runs.
#include "boomrt/control/default_gains.hpp"
#include "boomrt/control/effort_saturation.hpp"
#include "boomrt/control/envelope_protection.hpp"
#include "boomrt/control/joint_control.hpp"
#include "boomrt/control/joint_estimator.hpp"
#include "boomrt/control/payload_estimator.hpp"
#include "boomrt/control/quintic.hpp"
#include "boomrt/control/reference_generator.hpp"
#include "boomrt/dynamics/boom.hpp"  // the shipped booms

namespace boomrt::control {

#define BOOMRT_CONTROL_INSTANTIATIONS(EXTERN, S, N)                                                    \
  EXTERN template class JointEstimator<S, N>;                                                          \
  EXTERN template class ReferenceGenerator<S, N>;                                                      \
  EXTERN template class EnvelopeProtection<S, N>;                                                      \
  EXTERN template EstimatorConfigError validate<S, N>(const EstimatorConfig<S, N>&);                   \
  EXTERN template ReferenceConfigError validate<S, N>(const ReferenceLimits<S, N>&);                   \
  EXTERN template EffortCommand<S, N> saturate_effort<S, N>(const VecN<S, N>&, const VecN<S, N>&,      \
                                                            EffortCounters&);                          \
  EXTERN template VecN<S, N> pd_effort<S, N>(const PdGains<S, N>&, const VecN<S, N>&,                  \
                                             const VecN<S, N>&, const VecN<S, N>&, const VecN<S, N>&); \
  EXTERN template VecN<S, N> pd_gravity_effort<S, N>(const PdGains<S, N>&, const VecN<S, N>&,          \
                                                     const VecN<S, N>&, const VecN<S, N>&,             \
                                                     const VecN<S, N>&, const VecN<S, N>&);            \
  EXTERN template VecN<S, N> computed_torque_effort<S, N>(                                             \
             const ComputedTorqueGains<S, N>&, const Model<S, N>&, Data<S, N>&, const VecN<S, N>&,     \
             const VecN<S, N>&, const VecN<S, N>&, const VecN<S, N>&, const VecN<S, N>&,               \
             const BaseMotion<S>&);

#define BOOMRT_CONTROL_SCALAR_INSTANTIATIONS(EXTERN, S)                                   \
  EXTERN template QuinticExtremes<S> extremes<S>(const Quintic<S>&, S);                   \
  EXTERN template EnvelopeConfigError validate<S>(const EnvelopeConfig<S>&);             \
  EXTERN template PdGains<S, 4> paper_pd_gains<S>();                                     \
  EXTERN template PdGains<S, 5> default_pd_gains<S>();

#define BOOMRT_PAYLOAD_ESTIMATOR_INSTANTIATIONS(EXTERN, S, N)                             \
  EXTERN template class PayloadEstimator<S, N>;                                           \
  EXTERN template PayloadConfigError validate<S, N>(const PayloadEstimatorConfig<S, N>&);

// The control blocks also for a float 4-joint boom (the CAN set's scalars and joint counts).
#define BOOMRT_SHIPPED_CONTROL(EXTERN)                                              \
  BOOMRT_FOR_EACH_SHIPPED_BOOM(BOOMRT_CONTROL_INSTANTIATIONS, EXTERN)               \
  BOOMRT_CONTROL_INSTANTIATIONS(EXTERN, float, 4)                                   \
  BOOMRT_FOR_EACH_SHIPPED_BOOM(BOOMRT_PAYLOAD_ESTIMATOR_INSTANTIATIONS, EXTERN)     \
  BOOMRT_FOR_EACH_SHIPPED_SCALAR(BOOMRT_CONTROL_SCALAR_INSTANTIATIONS, EXTERN)

BOOMRT_SHIPPED_CONTROL(extern)

}  // namespace boomrt::control
