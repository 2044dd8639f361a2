#pragma once
// Receive state of one message: an E2E receiver per frame, the sample assembler,
// the last complete value and when it arrived. Fixed size, no heap.
#include <array>
#include <cstdint>
#include <type_traits>

#include "boomrt/can/e2e_receiver.hpp"
#include "boomrt/can/message_codec.hpp"
#include "boomrt/can/sample_assembler.hpp"

namespace boomrt::can {

namespace detail {
// M::kOutOfRangeUsable = false: a frame that decodes out of range (an undefined enum
// value, a field beyond its range) is counted and dropped, never part of a sample.
// Without it such a frame's clamped or substituted value is used.
template <class M, class = void>
struct out_of_range_usable : std::true_type {};
template <class M>
struct out_of_range_usable<M, std::void_t<decltype(M::kOutOfRangeUsable)>>
    : std::bool_constant<M::kOutOfRangeUsable> {};
}  // namespace detail

template <class M>
class MessageSlot {
 public:
  using Message = M;
  using Value = typename M::Value;
  static constexpr unsigned kFrames = M::kSpec.frames;

  void configure(const CanAddressing& a, const E2EReceiverConfig& cfg, std::uint64_t now_us) {
    for (unsigned k = 0; k < kFrames; ++k) {
      rx_[k].configure(frame_id(M::kSpec, a, k), data_id(M::kSpec, k), cfg, now_us);
    }
    assembler_.reset();
    fresh_ = false;
    have_value_ = false;
  }

  // Decodes and classifies a frame already routed to this message. `sample_complete`
  // is set when the frame completed a sample (the value was updated).
  E2EStatus receive(const Frame& f, const CanAddressing& a, std::uint64_t now_us,
                    CodecCounters& codec, DecodeStatus& decode_status, FrameInfo& info,
                    bool& sample_complete) {
    sample_complete = false;
    Value tmp = staging_;
    decode_status = decode<M>(f, a, tmp, info, codec);
    // The receiver of the frame's group extension judges it, also when the rest of
    // the id is wrong (the dispatcher routed it here by group extension).
    const unsigned ps = parse_id(f.id).pdu_specific();
    const unsigned index =
        ps >= M::kSpec.group_extension && ps < M::kSpec.group_extension + kFrames
            ? ps - M::kSpec.group_extension
            : 0U;
    const E2EStatus st = rx_[index].on_checked(decode_status, alive_counter(f), now_us);
    if (!usable(st)) return st;
    if (decode_status == DecodeStatus::kOutOfRange && !detail::out_of_range_usable<M>::value) {
      ++out_of_range_dropped_;  // the E2E check passed: the sender is alive, the value unusable
      return st;
    }
    staging_ = tmp;
    if (assembler_.add(index, info.alive_counter)) {
      value_ = staging_;
      value_time_us_ = now_us;
      fresh_ = true;
      have_value_ = true;
      sample_complete = true;
    }
    return st;
  }

  // Once per cycle: kTimeout when any frame has timed out, kOk when a complete
  // sample arrived since the last poll, else kNoNewData.
  E2EStatus poll(std::uint64_t now_us) {
    bool timeout = false;
    for (unsigned k = 0; k < kFrames; ++k) {
      if (rx_[k].poll(now_us) == E2EStatus::kTimeout) timeout = true;
    }
    if (timeout) {
      fresh_ = false;
      return E2EStatus::kTimeout;
    }
    if (fresh_) {
      fresh_ = false;
      return E2EStatus::kOk;
    }
    return E2EStatus::kNoNewData;
  }

  const Value& value() const { return value_; }
  bool has_value() const { return have_value_; }
  std::uint64_t value_time_us() const { return value_time_us_; }
  const E2EReceiver& receiver(unsigned frame_index) const { return rx_[frame_index]; }
  const SampleAssembler<kFrames>& assembler() const { return assembler_; }
  // Frames dropped for a field out of range (messages with kOutOfRangeUsable = false).
  std::uint32_t out_of_range_dropped() const { return out_of_range_dropped_; }

 private:
  std::array<E2EReceiver, kFrames> rx_{};
  SampleAssembler<kFrames> assembler_{};
  Value staging_{};
  Value value_{};
  std::uint64_t value_time_us_ = 0;
  bool fresh_ = false;
  bool have_value_ = false;
  std::uint32_t out_of_range_dropped_ = 0;  // monotonic
};

}  // namespace boomrt::can
