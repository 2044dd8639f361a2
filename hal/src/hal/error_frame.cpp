#include "boomrt/hal/error_frame.hpp"

namespace boomrt::hal {

void count_error_frame(const can::Frame& frame, CanCounters& c, bool& bus_off) noexcept {
  if (!frame.error()) return;
  const std::uint32_t cls = frame.id;
  ++c.err_frames;
  if ((cls & err::kTxTimeout) != 0U) ++c.err_tx_timeout;
  if ((cls & err::kLostArbitration) != 0U) ++c.err_lost_arbitration;
  if ((cls & err::kController) != 0U) ++c.err_controller;
  if ((cls & err::kProtocol) != 0U) ++c.err_protocol;
  if ((cls & err::kTransceiver) != 0U) ++c.err_transceiver;
  if ((cls & err::kNoAck) != 0U) ++c.err_no_ack;
  if ((cls & err::kBusError) != 0U) ++c.err_bus_error;
  if ((cls & err::kBusOff) != 0U) {
    ++c.err_bus_off;
    bus_off = true;
  }
  if ((cls & err::kRestarted) != 0U) {
    ++c.err_restarted;
    bus_off = false;
  }
}

}  // namespace boomrt::hal
