// Explicit instantiations of the stability-optimal tip shape (double and float).
#include "boomrt/truck/stable_tip_shape.hpp"

namespace boomrt {
namespace truck {

template class StableTipShape<double, 5>;
template class StableTipShape<double, 4>;
template class StableTipShape<float, 5>;

}  // namespace truck
}  // namespace boomrt
