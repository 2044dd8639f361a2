#pragma once
// The ECU's telemetry as the boom node last decoded it: each message's value,
// whether one has arrived, and when (the node's time at the frame that completed it).
#include <cstdint>

#include "boomrt/can/message_set.hpp"

namespace boomrt::sim {

template <class V>
struct Received {
  V value{};
  bool has = false;
  std::uint64_t time_us = 0;
};

struct EcuTelemetry {
  Received<can::ControllerStatus> controller_status;
  Received<can::Heartbeat> ecu_heartbeat;
  Received<can::WheelLoads<double>> wheel_loads;
  Received<can::CgWrench<double>> cg_wrench;
  Received<can::StabilityMeasures<double>> stability;
  Received<can::EnvelopeStatus<double>> envelope_status;
  Received<can::PayloadEstimate<double>> payload_estimate;
  Received<can::TipStatus<double>> tip_status;
};

}  // namespace boomrt::sim
