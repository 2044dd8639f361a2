// Explicit instantiations of the truck-under-boom helpers for the default 5-joint
// boom, in double and float, so the no-heap symbol check reads their code.
#include "boomrt/truck/boom_load_cases.hpp"

namespace boomrt {
namespace truck {

#define BOOMRT_INSTANTIATE_BOOM_CASES(S, N)                                                    \
  template Wrench<S> held_boom_cg_wrench<S, N>(const Model<S, N>&, Data<S, N>&,               \
                                               const VecN<S, N>&, const Vec3<S>&);            \
  template StabilityCheck<S> check_boom_poses<S, N, 16>(                                      \
      const Model<S, N>&, Data<S, N>&, const TruckModel<S>&, const PoseGrid<S, N, 16>&,       \
      const Vec3<S>*, std::size_t, const StabilityThresholds<S>&);                            \
  template A92Result<S> a92_stability_check<S, N, 16>(const ModelParams<S, N>&, S,            \
                                                      const TruckModel<S>&,                   \
                                                      const PoseGrid<S, N, 16>&, std::size_t, \
                                                      const StabilityThresholds<S>&);

BOOMRT_INSTANTIATE_BOOM_CASES(double, 5)
BOOMRT_INSTANTIATE_BOOM_CASES(float, 5)

#undef BOOMRT_INSTANTIATE_BOOM_CASES

}  // namespace truck
}  // namespace boomrt
