// The ECU node for the shipped booms, like the executive: the default 5-joint boom
// in double and float, the paper's 4-joint boom in double.
#include "boomrt/ecu/ecu_node.hpp"

namespace boomrt::ecu {

template class EcuNode<double, 5>;
template class EcuNode<double, 4>;
template class EcuNode<float, 5>;

}  // namespace boomrt::ecu
