// The boom algorithms for the shipped joint counts and scalars (boom.hpp declares them
// extern): their code sits in the core archive, where the no-heap symbol check reads it.
#include "boomrt/dynamics/boom.hpp"

namespace boomrt {

BOOMRT_SHIPPED_BOOMS()

}  // namespace boomrt
