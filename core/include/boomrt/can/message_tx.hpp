#pragma once
// The sending side of one message: owns its alive counter and codec counters, so
// a node's transmit path is one call per message per cycle. The counter advances
// only when frames were produced, so a refused sample (NaN) leaves no gap that the
// receiver would count as lost. Fixed size, no heap.
#include <array>
#include <cstdint>

#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

template <class M>
class MessageTx {
 public:
  using Value = typename M::Value;
  static constexpr unsigned kFrames = M::kSpec.frames;

  // Encodes every frame of the next sample with the current counter.
  EncodeStatus encode(const Value& value, const CanAddressing& addressing,
                      std::array<Frame, kFrames>& out) {
    const EncodeStatus st = encode_all<M>(value, counter_, addressing, out);
    count(counters_, st);
    if (st == EncodeStatus::kOk || st == EncodeStatus::kSaturated) {
      counter_ = next_alive_counter(counter_);
    }
    return st;
  }

  // Restarts the sequence (e.g. after a bus-off recovery); counters are kept.
  void reset(std::uint8_t counter = 0) { counter_ = counter > kE2eMaxCounter ? 0 : counter; }

  std::uint8_t next_counter() const { return counter_; }
  const CodecCounters& counters() const { return counters_; }

 private:
  std::uint8_t counter_ = 0;
  CodecCounters counters_{};
};

}  // namespace boomrt::can
