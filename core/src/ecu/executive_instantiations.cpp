// The executive for the shipped booms: the default 5-joint boom in double and float,
// the paper's 4-joint boom in double.
#include "boomrt/ecu/executive.hpp"

namespace boomrt::ecu {

template class Executive<double, 5>;
template class Executive<double, 4>;
template class Executive<float, 5>;

}  // namespace boomrt::ecu
