// The executive for the shipped booms (executive.hpp declares them extern).
#include "boomrt/ecu/executive.hpp"

namespace boomrt::ecu {

BOOMRT_SHIPPED_EXECUTIVES()

}  // namespace boomrt::ecu
