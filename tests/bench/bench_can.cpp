// CAN codec costs per 1 kHz cycle: encoding the joint-position sample (3 frames
// for the 5-joint boom), dispatching it through the receiver, and the E2E CRC.
#include <benchmark/benchmark.h>

#include "boomrt/can/rx_dispatcher.hpp"

namespace {

using namespace boomrt::can;
using Set = MessageSet<double, 5>;

JointPositions<double, 5> sample() {
  JointPositions<double, 5> p;
  p.position_rad_or_m = {1.2, 0.26, 0.4, 0.6, 0.3};
  return p;
}

void BM_boomrt_can_encode_joint_positions(benchmark::State& state) {
  JointPositions<double, 5> p = sample();
  std::array<Frame, 3> frames;
  std::uint8_t counter = 0;
  for (auto _ : state) {
    p.position_rad_or_m[0] += 1e-6;
    benchmark::DoNotOptimize(encode_all<Set::Positions>(p, counter, CanAddressing{}, frames));
    benchmark::DoNotOptimize(frames);
    counter = next_alive_counter(counter);
  }
  state.SetItemsProcessed(state.iterations() * 3);
}
BENCHMARK(BM_boomrt_can_encode_joint_positions);

void BM_boomrt_can_decode_joint_positions(benchmark::State& state) {
  // All 15 counter values pre-encoded so every dispatch is a fresh, OK frame.
  std::array<std::array<Frame, 3>, 15> frames;
  for (std::uint8_t c = 0; c < 15; ++c) encode_all<Set::Positions>(sample(), c, CanAddressing{}, frames[c]);
  RxDispatcher<double, 5> rx;
  rx.configure(CanAddressing{}, RxConfig{}, 0);
  std::uint64_t now_us = 0;
  std::size_t c = 0;
  for (auto _ : state) {
    now_us += 1000;
    for (const Frame& f : frames[c]) benchmark::DoNotOptimize(rx.dispatch(f, now_us));
    benchmark::DoNotOptimize(rx.joint_positions().poll(now_us));
    c = (c + 1) % 15;
  }
  if (rx.joint_positions().assembler().counters().complete != state.iterations()) {
    state.SkipWithError("samples were not all delivered");
  }
  state.SetItemsProcessed(state.iterations() * 3);
}
BENCHMARK(BM_boomrt_can_decode_joint_positions);

void BM_boomrt_can_e2e_crc(benchmark::State& state) {
  Frame f;
  f.data = {0, 1, 2, 3, 4, 5, 6, 7};
  for (auto _ : state) {
    f.data[3] = static_cast<std::uint8_t>(f.data[3] + 1);
    benchmark::DoNotOptimize(e2e_crc(0xFF10, f.data));
  }
}
BENCHMARK(BM_boomrt_can_e2e_crc);

}  // namespace
