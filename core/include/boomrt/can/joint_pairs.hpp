#pragma once
// The per-joint part of the joint messages (JointPositions, JointCommands, JointEfforts,
// SetPoint): M joints per frame (two in each), joint frame k carrying joints Mk .. Mk+M-1
// in the M slot signals; the last frame of an odd joint count leaves its last slot 0.
#include <array>
#include <cstddef>

#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

template <typename S, std::size_t N, unsigned M>
EncodeStatus put_joint_pair(Payload& d, unsigned k, const SignalSpec (&slots)[M], const std::array<S, N>& joints) {
  EncodeStatus st = EncodeStatus::kOk;
  for (unsigned slot = 0; slot < M; ++slot) {
    const unsigned j = k * M + slot;
    if (j >= N) break;
    st = worst(st, put_physical(d, slots[slot], joints[j]));
  }
  return st;
}

template <typename S, std::size_t N, unsigned M>
void get_joint_pair(const Payload& d, unsigned k, const SignalSpec (&slots)[M], std::array<S, N>& joints,
                    bool& out_of_range) {
  for (unsigned slot = 0; slot < M; ++slot) {
    const unsigned j = k * M + slot;
    if (j >= N) break;
    joints[j] = get_physical<S>(d, slots[slot], out_of_range);
  }
}

}  // namespace boomrt::can
