// The plant for the joint counts the CLI dispatches on (4 and 5), compiled once.
#include "boomrt/sim/boom_truck_plant.hpp"

namespace boomrt::sim {

template class BoomTruckPlant<4>;
template class BoomTruckPlant<5>;

}  // namespace boomrt::sim
