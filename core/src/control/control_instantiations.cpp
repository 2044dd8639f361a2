// The control blocks for the shipped joint counts and scalars (control.hpp declares them
// extern): their code sits in the core archive, where the no-heap symbol check reads it.
#include "boomrt/control/control.hpp"

namespace boomrt::control {

BOOMRT_SHIPPED_CONTROL()

}  // namespace boomrt::control
