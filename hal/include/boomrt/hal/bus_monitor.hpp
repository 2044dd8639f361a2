#pragma once
// An observer of every frame a bus carries, both directions, as it goes on the wire:
// what a capture (candump) of the bus would record. Called on the sender's thread;
// it must not block a real-time sender, so only a simulation's bus takes one.
#include "boomrt/can/frame.hpp"

namespace boomrt::hal {

class BusMonitor {
 public:
  virtual ~BusMonitor() = default;
  // `frame.timestamp_us` is the bus clock's time of the frame on the wire.
  virtual void on_wire(const can::Frame& frame) noexcept = 0;
};

}  // namespace boomrt::hal
