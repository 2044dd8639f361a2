// Explicit instantiations of the tip move for the shipped booms.
#include "boomrt/ecu/tip_move.hpp"

namespace boomrt::ecu {

BOOMRT_SHIPPED_TIP_MOVES()

}  // namespace boomrt::ecu
