#pragma once
// The message set's codec, receive slots and transmitters for the joint counts and
// scalars boomrt ships (the paper's 4-joint boom, the default 5-joint boom; double and
// float), declared extern: src/can defines them (EXTERN empty) and every other user links
// that code, so the no-heap symbol check on the core archive reads what runs.
// message_set.hpp includes this last; it needs the whole set.
#include "boomrt/can/message_set.hpp"
#include "boomrt/can/message_slot.hpp"
#include "boomrt/can/message_tx.hpp"

namespace boomrt::can {

// One message type M (the variadic argument: a template-id may hold commas).
#define BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, ...)                                          \
  EXTERN template EncodeStatus encode<__VA_ARGS__>(const __VA_ARGS__::Value&, unsigned,         \
                                                   std::uint8_t, const CanAddressing&, Frame&); \
  EXTERN template EncodeStatus encode<__VA_ARGS__>(const __VA_ARGS__::Value&, unsigned,         \
                                                   std::uint8_t, const CanAddressing&, Frame&,  \
                                                   CodecCounters&);                             \
  EXTERN template EncodeStatus encode_all<__VA_ARGS__>(                                         \
      const __VA_ARGS__::Value&, std::uint8_t, const CanAddressing&,                            \
      std::array<Frame, __VA_ARGS__::kSpec.frames>&);                                           \
  EXTERN template DecodeStatus decode<__VA_ARGS__>(const Frame&, const CanAddressing&,          \
                                                   __VA_ARGS__::Value&, FrameInfo&);            \
  EXTERN template DecodeStatus decode<__VA_ARGS__>(const Frame&, const CanAddressing&,          \
                                                   __VA_ARGS__::Value&, FrameInfo&,             \
                                                   CodecCounters&);                             \
  EXTERN template class MessageSlot<__VA_ARGS__>;                                               \
  EXTERN template class MessageTx<__VA_ARGS__>;

// The messages whose size follows the boom: S scalar, N joints.
#define BOOMRT_CAN_BOOM_MESSAGES(EXTERN, S, N)                                     \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, JointPositionsMessage<S, N>)           \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, JointCommandsMessage<S, N>)            \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, JointEffortsMessage<S, N>)             \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, SetPointMessage<S, N>)

#define BOOMRT_CAN_SCALAR_MESSAGES(EXTERN, S)                                      \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, WheelLoadsMessage<S>)                  \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, CgWrenchMessage<S>)                    \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, StabilityMessage<S>)                   \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, EnvelopeStatusMessage<S>)              \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, PayloadEstimateMessage<S>)           \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, TipSetPointMessage<S>)               \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, TipStatusMessage<S>)

#define BOOMRT_SHIPPED_CAN_MESSAGES(EXTERN)                                        \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, ControllerStatusMessage)               \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, EcuHeartbeatMessage)                   \
  BOOMRT_CAN_MESSAGE_INSTANTIATIONS(EXTERN, BoomHeartbeatMessage)                  \
  BOOMRT_CAN_SCALAR_MESSAGES(EXTERN, double)                                       \
  BOOMRT_CAN_SCALAR_MESSAGES(EXTERN, float)                                        \
  BOOMRT_CAN_BOOM_MESSAGES(EXTERN, double, 4)                                      \
  BOOMRT_CAN_BOOM_MESSAGES(EXTERN, double, 5)                                      \
  BOOMRT_CAN_BOOM_MESSAGES(EXTERN, float, 4)                                       \
  BOOMRT_CAN_BOOM_MESSAGES(EXTERN, float, 5)

BOOMRT_SHIPPED_CAN_MESSAGES(extern)

}  // namespace boomrt::can
