#pragma once
// The actuator side of JointCommands: one E2E receiver per frame, the sample
// assembler, and the last complete command. Stricter than core's MessageSlot, because
// this value moves the boom: a frame with a field out of its range (a broken or
// foreign sender) drops the whole sample, and a sample whose frames disagree on the
// mode is not taken. The complete command is kept in the plant's terms (the mode mapped
// from the wire's; a mode the plant does not know is out of range). Fixed size, no heap.
#include <array>
#include <cstdint>

#include "boomrt/can/e2e_receiver.hpp"
#include "boomrt/can/joint_commands.hpp"
#include "boomrt/can/message_codec.hpp"
#include "boomrt/can/sample_assembler.hpp"
#include "boomrt/sim/actuator_mode_wire.hpp"
#include "boomrt/sim/boom_node_counters.hpp"

namespace boomrt::sim {

template <int N>
class CommandReceiver {
 public:
  using Message = can::JointCommandsMessage<double, N>;
  using Value = typename Message::Value;
  static constexpr unsigned kFrames = Message::kSpec.frames;

  void configure(const can::CanAddressing& a, std::uint64_t timeout_us, std::uint64_t now_us) {
    addressing_ = a;
    const can::E2EReceiverConfig cfg{2, timeout_us};
    for (unsigned k = 0; k < kFrames; ++k) {
      rx_[k].configure(can::frame_id(Message::kSpec, a, k), can::data_id(Message::kSpec, k), cfg,
                       now_us);
    }
    assembler_.reset();
    staging_ = Value{};
    command_ = ActuatorCommand<N>{};
    value_time_us_ = 0;
    has_value_ = false;
  }

  // A frame the node routed here: a JointCommands group extension from the ECU's
  // source address. True when it completed a command.
  bool receive(const can::Frame& f, std::uint64_t now_us, BoomNodeCounters& c) {
    Value tmp = staging_;
    can::FrameInfo info;
    const can::DecodeStatus ds = can::decode<Message>(f, addressing_, tmp, info, codec_);
    const unsigned ps = can::parse_id(f.id).pdu_specific();
    const unsigned k = ps - Message::kSpec.group_extension;  // routed by group extension
    if (k >= kFrames) return false;
    const std::uint32_t lost_before = rx_[k].counters().lost_frames;
    const can::E2EStatus st = rx_[k].on_checked(ds, can::alive_counter(f), now_us);
    switch (st) {
      case can::E2EStatus::kOk:
      case can::E2EStatus::kOkSomeLost:
        break;
      case can::E2EStatus::kRepeated: ++c.command_repeated; return false;
      case can::E2EStatus::kWrongSequence: ++c.command_wrong_sequence; return false;
      case can::E2EStatus::kBadCrc:
        switch (ds) {
          case can::DecodeStatus::kBadDlc: ++c.command_bad_dlc; break;
          case can::DecodeStatus::kBadCrc: ++c.command_bad_crc; break;
          case can::DecodeStatus::kBadCounter: ++c.command_bad_counter; break;
          case can::DecodeStatus::kWrongId:
          case can::DecodeStatus::kOk:
          case can::DecodeStatus::kOutOfRange:
            ++c.command_wrong_id;
            break;
        }
        return false;
      case can::E2EStatus::kNoNewData:
      case can::E2EStatus::kTimeout:
        return false;  // poll() results, never a frame's
    }
    c.command_lost_frames += rx_[k].counters().lost_frames - lost_before;
    if (ds == can::DecodeStatus::kOutOfRange) {
      ++c.command_out_of_range;
      assembler_.reset();  // the rest of this sample is not taken either
      return false;
    }
    ++c.command_frames_ok;
    staging_ = tmp;
    frame_mode_[k] = tmp.mode;
    const std::uint32_t incomplete_before = assembler_.counters().incomplete;
    const bool complete = assembler_.add(k, info.alive_counter);
    c.command_incomplete += assembler_.counters().incomplete - incomplete_before;
    if (!complete) return false;
    for (unsigned j = 1; j < kFrames; ++j) {
      if (frame_mode_[j] != frame_mode_[0]) {
        ++c.command_mode_mismatch;
        return false;
      }
    }
    ActuatorMode mode = ActuatorMode::kDisabled;
    if (!from_wire(staging_.mode, mode)) {  // the decoder refuses these first; never taken
      ++c.command_out_of_range;
      return false;
    }
    command_.mode = mode;
    command_.effort_Nm_or_N = staging_.effort_Nm_or_N;
    value_time_us_ = now_us;
    has_value_ = true;
    ++c.command_samples;
    return true;
  }

  bool has_value() const { return has_value_; }
  const ActuatorCommand<N>& command() const { return command_; }
  std::uint64_t value_time_us() const { return value_time_us_; }
  const can::E2EReceiver& receiver(unsigned frame_index) const { return rx_[frame_index]; }
  const can::CodecCounters& codec_counters() const { return codec_; }

 private:
  can::CanAddressing addressing_{};
  std::array<can::E2EReceiver, kFrames> rx_{};
  can::SampleAssembler<kFrames> assembler_{};
  std::array<can::CommandMode, kFrames> frame_mode_{};
  Value staging_{};
  ActuatorCommand<N> command_{};
  std::uint64_t value_time_us_ = 0;
  bool has_value_ = false;
  can::CodecCounters codec_{};
};

}  // namespace boomrt::sim
