// The ECU node for the shipped booms (ecu_node.hpp declares them extern).
#include "boomrt/ecu/ecu_node.hpp"

namespace boomrt::ecu {

BOOMRT_SHIPPED_ECU_NODES()

}  // namespace boomrt::ecu
