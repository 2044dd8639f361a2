// The truck algorithms in double and float (truck.hpp declares them extern): their code
// sits in the core archive, where the no-heap symbol check reads it.
#include "boomrt/truck/truck.hpp"

namespace boomrt {
namespace truck {

BOOMRT_SHIPPED_TRUCKS()

}  // namespace truck
}  // namespace boomrt
