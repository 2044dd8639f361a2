// The truck-under-boom helpers for the default 5-joint boom in double and float
// (boom_load_cases.hpp declares them extern), so the no-heap symbol check reads their code.
#include "boomrt/truck/boom_load_cases.hpp"

namespace boomrt {
namespace truck {

BOOMRT_SHIPPED_BOOM_CASES()

}  // namespace truck
}  // namespace boomrt
