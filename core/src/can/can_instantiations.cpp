// The CAN codec, receive slots, transmitters and dispatchers for the shipped joint counts
// and scalars (shipped_messages.hpp and rx_dispatcher.hpp declare them extern): their code
// sits in the core archive, where the no-heap symbol check reads it.
#include "boomrt/can/rx_dispatcher.hpp"

namespace boomrt::can {

BOOMRT_SHIPPED_CAN_MESSAGES()
BOOMRT_SHIPPED_RX_DISPATCHERS()

}  // namespace boomrt::can
