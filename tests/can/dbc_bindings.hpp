#pragma once
// Ties each DBC message and signal name of config/boomrt.dbc to the C++ codec's
// value structs (N = 5, double), so the tests can drive the codec from the DBC.
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "boomrt/can/message_set.hpp"

namespace boomrt::test {

struct AllValues {
  can::JointPositions<double, 5> positions;
  can::JointCommands<double, 5> commands;
  can::WheelLoads<double> wheels;
  can::CgWrench<double> wrench;
  can::StabilityMeasures<double> stability;
  can::ControllerStatus status;
  can::Heartbeat ecu_heartbeat;
  can::Heartbeat boom_heartbeat;
  can::EnvelopeStatus<double> envelope;
  can::SetPoint<double, 5> set_point;
  can::JointEfforts<double, 5> efforts;
  can::PayloadEstimate<double> payload;
  can::TipSetPoint<double> tip_set_point;
  can::TipStatus<double> tip_status;
};

struct SignalBinding {
  std::function<void(AllValues&, double)> set;
  std::function<double(const AllValues&)> get;
};

struct MessageBinding {
  std::map<std::string, SignalBinding> signals;  // every signal but CRC and AliveCounter
  std::function<can::EncodeStatus(const AllValues&, std::uint8_t counter, const can::CanAddressing&,
                                  can::Frame&)>
      encode;
  std::function<can::DecodeStatus(const can::Frame&, const can::CanAddressing&, AllValues&,
                                  can::FrameInfo&)>
      decode;
  std::uint32_t id29 = 0;         // from the C++ message spec, default addressing
  std::uint16_t data_id = 0;      // from the C++ message spec
};

// DBC message name -> binding.
std::map<std::string, MessageBinding> make_dbc_bindings();

}  // namespace boomrt::test
