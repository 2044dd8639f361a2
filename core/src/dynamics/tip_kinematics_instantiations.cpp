// Explicit instantiations of the tip-space inverse for the shipped chains, in double
// and float: the code lands in the core library, where the no-heap symbol check and
// the bare-metal build see it.
#include "boomrt/dynamics/tip_kinematics.hpp"

namespace boomrt {

template class TipChain<double, 5>;
template class TipChain<double, 4>;
template class TipChain<float, 5>;

}  // namespace boomrt
