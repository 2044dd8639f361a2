#pragma once
// The receive filter of one boomrt node, built from the message set itself: every
// frame of every message the *other* node sends, exact 29-bit id, DLC 8. So the
// kernel (CAN_RAW_FILTER) wakes the loop only for frames it will decode, and a
// change of source addresses moves the filter with it.
#include <cstdint>

#include "boomrt/can/j1939_id.hpp"
#include "boomrt/can/message_set.hpp"
#include "boomrt/can/ssi2.hpp"
#include "boomrt/hal/can_filter.hpp"

namespace boomrt::hal {

namespace detail {
template <class M>
bool add_message(CanFilterList& list, const can::CanAddressing& a, can::Sender from) {
  if (M::kSpec.sender != from) return true;
  for (unsigned k = 0; k < M::kSpec.frames; ++k) {
    if (!list.add_exact(can::frame_id(M::kSpec, a, k), true, can::kE2eDlc)) return false;
  }
  return true;
}
}  // namespace detail

// Filters for the frames sent by `from` (kBoomSensor and kOperator: what the ECU
// receives; kEcu: what the boom sensor node and telemetry receive). false if the list
// ran out of room (it then holds the filters that fitted).
template <typename S, int N>
bool add_filters_for_sender(CanFilterList& list, const can::CanAddressing& a, can::Sender from) {
  using Set = can::MessageSet<S, N>;
  return detail::add_message<typename Set::EcuHeartbeat>(list, a, from) &&
         detail::add_message<typename Set::BoomHeartbeat>(list, a, from) &&
         detail::add_message<typename Set::Status>(list, a, from) &&
         detail::add_message<typename Set::Positions>(list, a, from) &&
         detail::add_message<typename Set::Commands>(list, a, from) &&
         detail::add_message<typename Set::Wheels>(list, a, from) &&
         detail::add_message<typename Set::Wrench>(list, a, from) &&
         detail::add_message<typename Set::Stability>(list, a, from) &&
         detail::add_message<typename Set::Envelope>(list, a, from) &&
         detail::add_message<typename Set::SetPoint>(list, a, from) &&
         detail::add_message<typename Set::Efforts>(list, a, from) &&
         detail::add_message<typename Set::Payload>(list, a, from) &&
         detail::add_message<typename Set::TipSetPoint>(list, a, from) &&
         detail::add_message<typename Set::TipStatus>(list, a, from);
}

// A standard SAE J1939 message, not one of boomrt's own: its PGN from one source
// address, at any priority (J1939 receivers match PGN and source address, and a
// sender may change the priority), with an exact length. false if the list is full
// or the PGN is wider than 18 bits.
inline bool add_j1939_filter(CanFilterList& list, std::uint32_t pgn, std::uint8_t source_address, std::uint8_t dlc) {
  if ((pgn & ~0x3FFFFU) != 0U) return false;
  CanIdFilter f;
  f.id = can::make_id(can::J1939Id{0, pgn, source_address});
  f.mask = 0x03FFFFFFU;  // every bit but the 3 priority bits
  f.extended = true;
  f.expected_dlc = dlc;
  return list.add(f);
}

// The chassis tilt sensor's SSI2 (a standard J1939 PGN, docs/can.md): PGN and source
// address exact, any priority (a J1939 receiver does not judge by it) and any length,
// so that a frame of the wrong length reaches the receiver and is counted there.
// false if the list is full.
inline bool add_tilt_sensor_filter(CanFilterList& list, std::uint8_t source_address) {
  CanIdFilter f;
  f.id = can::ssi2_id(source_address);
  f.mask = 0x03FFFFFFU;  // all but the three priority bits
  f.extended = true;
  return list.add(f);
}

// What the ECU's receive filter depends on. A further message the ECU receives
// (e.g. a standard J1939 one from a configured source address) adds its field here
// and one line to ecu_receive_filters below.
struct EcuReceiveConfig {
  can::CanAddressing addressing{};
  bool tilt_sensor = false;  // the chassis tilt sensor's SSI2 too
  std::uint8_t tilt_source_address = can::kSsi2DefaultSourceAddress;
};

// The ECU's receive filter: every frame of every message the boom sensor node and
// the operator console send (exact 29-bit id, exact DLC). The one list boomrt-ecu,
// boomrt-loopbench, the simulator's ECU and the tests install. `list` is cleared
// first; false if it ran out of room.
template <typename S, int N>
bool ecu_receive_filters(const EcuReceiveConfig& config, CanFilterList& list) {
  list.clear();
  return add_filters_for_sender<S, N>(list, config.addressing, can::Sender::kBoomSensor) &&
         add_filters_for_sender<S, N>(list, config.addressing, can::Sender::kOperator) &&
         (!config.tilt_sensor || add_tilt_sensor_filter(list, config.tilt_source_address));
}


}  // namespace boomrt::hal
