#include "boomrt/sim/boom_can_node.hpp"

namespace boomrt::sim {

template class BoomCanNode<4>;
template class BoomCanNode<5>;

}  // namespace boomrt::sim
