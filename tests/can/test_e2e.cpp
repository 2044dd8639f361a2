// CRC-8/SAE-J1850, boomrt's E2E variant, the alive counter, J1939 ids and every
// classification of the E2E receiver, checked against hand-derived values and a
// bit-at-a-time reference CRC.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "boomrt/can/crc8_sae_j1850.hpp"
#include "boomrt/can/e2e_protection.hpp"
#include "boomrt/can/e2e_receiver.hpp"
#include "boomrt/can/j1939_id.hpp"
#include "reference_crc.hpp"

namespace {

using namespace boomrt::can;

TEST(Crc8SaeJ1850, CheckValueOver123456789) {
  const std::uint8_t in[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc8_sae_j1850(in, sizeof in), 0x4B);
  EXPECT_EQ(crc8_sae_j1850_bytes(in, sizeof in), 0x4B);
  EXPECT_EQ(boomrt::test::reference_crc8_j1850({in, in + 9}), 0x4B);
}

TEST(Crc8SaeJ1850, KnownVectorsFromTheAutosarCrcLibrary) {
  // AUTOSAR SWS CRC Library, Crc_CalculateCRC8 (SAE J1850) examples.
  auto crc = [](std::vector<std::uint8_t> v) { return crc8_sae_j1850(v.data(), v.size()); };
  EXPECT_EQ(crc({0x00, 0x00, 0x00, 0x00}), 0x59);
  EXPECT_EQ(crc({0xF2, 0x01, 0x83}), 0x37);
  EXPECT_EQ(crc({0x0F, 0xAA, 0x00, 0x55}), 0x79);
  EXPECT_EQ(crc({0x00, 0xFF, 0x55, 0x11}), 0xB8);
  EXPECT_EQ(crc({0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}), 0xCB);
  EXPECT_EQ(crc({0x92, 0x6B, 0x55}), 0x8C);
  EXPECT_EQ(crc({0xFF, 0xFF, 0xFF, 0xFF}), 0x74);
}

TEST(Crc8SaeJ1850, TableMatchesBitwiseReferenceOnRandomBuffers) {
  std::mt19937 rng(42);
  for (int t = 0; t < 2000; ++t) {
    std::vector<std::uint8_t> v(static_cast<std::size_t>(rng() % 17));
    for (auto& b : v) b = static_cast<std::uint8_t>(rng());
    ASSERT_EQ(crc8_sae_j1850(v.data(), v.size()), boomrt::test::reference_crc8_j1850(v));
  }
}

TEST(E2eProtection, CrcCoversDataIdLowHighThenBytes1To7) {
  std::mt19937 rng(7);
  for (int t = 0; t < 2000; ++t) {
    Frame f;
    for (auto& b : f.data) b = static_cast<std::uint8_t>(rng());
    const auto id = static_cast<std::uint16_t>(rng());
    const std::uint8_t c = e2e_crc(id, f.data);
    ASSERT_EQ(c, boomrt::test::reference_e2e_crc(id, f.data.data()));
    // Byte 0 (where the CRC goes) is not part of it.
    f.data[0] = static_cast<std::uint8_t>(f.data[0] + 1);
    ASSERT_EQ(e2e_crc(id, f.data), c);
  }
  // A hand-checkable case: data ID 0xFF10, bytes 1..7 zero ->
  // CRC-8/SAE-J1850 over 10 FF 00 00 00 00 00 00 00.
  Frame z;
  const std::vector<std::uint8_t> bytes{0x10, 0xFF, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(e2e_crc(0xFF10, z.data), boomrt::test::reference_crc8_j1850(bytes));
}

TEST(E2eProtection, AliveCounterWrapsFrom14To0And15IsInvalid) {
  std::uint8_t c = 0;
  std::vector<std::uint8_t> seen;
  for (int i = 0; i < 31; ++i) {
    seen.push_back(c);
    c = next_alive_counter(c);
  }
  for (int i = 0; i < 31; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], i % 15);
  EXPECT_EQ(next_alive_counter(14), 0);
  Frame f;
  f.id = 0x123;
  f.flags = Frame::kExtended;
  f.dlc = 8;
  f.data[1] = 0xA0;
  e2e_protect(f, 0x1234, 14);
  EXPECT_EQ(f.data[1], 0xAE) << "the counter nibble keeps bits 4-7";
  EXPECT_EQ(e2e_check(f, 0x123, 0x1234), DecodeStatus::kOk);
  f.data[1] = 0xAF;  // counter 15 under a valid CRC
  f.data[0] = e2e_crc(0x1234, f.data);
  EXPECT_EQ(e2e_check(f, 0x123, 0x1234), DecodeStatus::kBadCounter);
}

TEST(J1939Id, BuildAndParseProprietaryB) {
  // Priority 2, PGN 0xFF10, SA 0x81: 010 0 0 11111111 00010000 10000001.
  EXPECT_EQ(make_id(2, 0x10, 0x81), 0x08FF1081U);
  EXPECT_EQ(make_id(6, 0x01, 0x80), 0x18FF0180U);
  EXPECT_EQ(make_id(7, 0xFF, 0xFF), 0x1CFFFFFFU);  // EDP = DP = 0
  const J1939Id id = parse_id(0x0CFF3380U);
  EXPECT_EQ(id.priority, 3);
  EXPECT_EQ(id.pgn, 0xFF33U);
  EXPECT_EQ(id.pdu_format(), 0xFF);
  EXPECT_EQ(id.pdu_specific(), 0x33);
  EXPECT_EQ(id.source_address, 0x80);
  EXPECT_TRUE(is_proprietary_b(id));
  EXPECT_FALSE(is_proprietary_b(parse_id(0x18FEF100U)));  // J1939 CCVS (PGN 65265, PF 0xFE)
  for (std::uint32_t p = 0; p < 8; ++p) {
    for (std::uint32_t sa : {0U, 0x80U, 0xFEU}) {
      const std::uint32_t raw = make_id(J1939Id{static_cast<std::uint8_t>(p), 0x2FF22U, static_cast<std::uint8_t>(sa)});
      const J1939Id back = parse_id(raw);
      EXPECT_EQ(back.priority, p);
      EXPECT_EQ(back.pgn, 0x2FF22U);
      EXPECT_EQ(back.source_address, sa);
      EXPECT_EQ(raw & ~kIdMask29, 0U);
    }
  }
}

// --- the receiver --------------------------------------------------------------

constexpr std::uint32_t kId = 0x08FF1081U;
constexpr std::uint16_t kDataId = 0xFF10;

Frame protected_frame(std::uint8_t counter, std::uint8_t payload = 0x5A) {
  Frame f;
  f.id = kId;
  f.flags = Frame::kExtended;
  f.dlc = 8;
  for (std::size_t i = 2; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(payload + i);
  e2e_protect(f, kDataId, counter);
  return f;
}

E2EReceiver make_receiver(std::uint8_t max_delta = 2, std::uint64_t timeout_us = 10000,
                          std::uint64_t now_us = 1000) {
  E2EReceiver rx;
  rx.configure(kId, kDataId, E2EReceiverConfig{max_delta, timeout_us}, now_us);
  return rx;
}

TEST(E2eReceiver, InOrderFramesAreOkAcrossTheWrap) {
  E2EReceiver rx = make_receiver();
  std::uint8_t c = 9;
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(rx.on_frame(protected_frame(c), 2000U + static_cast<unsigned>(i)), E2EStatus::kOk) << int(c);
    c = next_alive_counter(c);
  }
  EXPECT_EQ(rx.counters().ok, 40U);
  EXPECT_EQ(rx.counters().bad_crc + rx.counters().repeated + rx.counters().wrong_sequence, 0U);
}

TEST(E2eReceiver, RepeatedFrameIsRepeatedAndNotFresh) {
  E2EReceiver rx = make_receiver();
  EXPECT_EQ(rx.on_frame(protected_frame(3), 2000), E2EStatus::kOk);
  EXPECT_EQ(rx.poll(2001), E2EStatus::kOk);
  EXPECT_EQ(rx.on_frame(protected_frame(3), 2500), E2EStatus::kRepeated);
  EXPECT_EQ(rx.poll(2501), E2EStatus::kNoNewData) << "a repeat is not new data";
  EXPECT_EQ(rx.last_ok_us(), 2000U) << "a repeat does not refresh the timeout";
  EXPECT_EQ(rx.counters().repeated, 1U);
}

TEST(E2eReceiver, JumpsWithinMaxDeltaAreOkSomeLostAndCountLostFrames) {
  E2EReceiver rx = make_receiver(3);
  EXPECT_EQ(rx.on_frame(protected_frame(13), 2000), E2EStatus::kOk);
  EXPECT_EQ(rx.on_frame(protected_frame(1), 3000), E2EStatus::kOkSomeLost);  // 13 -> 1: delta 3 over the wrap
  EXPECT_EQ(rx.counters().lost_frames, 2U);
  EXPECT_EQ(rx.on_frame(protected_frame(3), 4000), E2EStatus::kOkSomeLost);  // delta 2
  EXPECT_EQ(rx.counters().ok_some_lost, 2U);
  EXPECT_EQ(rx.counters().lost_frames, 3U);
  EXPECT_EQ(rx.last_ok_us(), 4000U);
}

TEST(E2eReceiver, JumpsBeyondMaxDeltaAreWrongSequenceThenResync) {
  E2EReceiver rx = make_receiver(2);
  EXPECT_EQ(rx.on_frame(protected_frame(0), 2000), E2EStatus::kOk);
  EXPECT_EQ(rx.poll(2001), E2EStatus::kOk);
  EXPECT_EQ(rx.on_frame(protected_frame(3), 3000), E2EStatus::kWrongSequence);  // delta 3 > 2
  EXPECT_EQ(rx.poll(3001), E2EStatus::kNoNewData) << "wrong-sequence data is not used";
  EXPECT_EQ(rx.last_ok_us(), 2000U);
  EXPECT_EQ(rx.on_frame(protected_frame(4), 4000), E2EStatus::kOk) << "resynchronised";
  // Every delta 0..14 against max delta 2, from the same reference.
  for (unsigned delta = 0; delta < 15; ++delta) {
    E2EReceiver r = make_receiver(2);
    ASSERT_EQ(r.on_frame(protected_frame(7), 2000), E2EStatus::kOk);
    const auto c = static_cast<std::uint8_t>((7 + delta) % 15);
    const E2EStatus want = delta == 0   ? E2EStatus::kRepeated
                           : delta == 1 ? E2EStatus::kOk
                           : delta == 2 ? E2EStatus::kOkSomeLost
                                        : E2EStatus::kWrongSequence;
    EXPECT_EQ(r.on_frame(protected_frame(c), 2100), want) << "delta " << delta;
  }
}

TEST(E2eReceiver, CorruptedWrongDlcWrongIdAndCounter15AreBadCrcWithDetail) {
  E2EReceiver rx = make_receiver();
  ASSERT_EQ(rx.on_frame(protected_frame(5), 2000), E2EStatus::kOk);
  Frame corrupt = protected_frame(6);
  corrupt.data[4] ^= 0x10;
  EXPECT_EQ(rx.on_frame(corrupt, 2100), E2EStatus::kBadCrc);
  Frame short_frame = protected_frame(6);
  short_frame.dlc = 7;
  EXPECT_EQ(rx.on_frame(short_frame, 2200), E2EStatus::kBadCrc);
  Frame other = protected_frame(6);
  other.id = kId + 1;
  EXPECT_EQ(rx.on_frame(other, 2300), E2EStatus::kBadCrc);
  Frame standard = protected_frame(6);
  standard.flags = 0;
  EXPECT_EQ(rx.on_frame(standard, 2350), E2EStatus::kBadCrc);
  Frame rtr = protected_frame(6);
  rtr.flags = Frame::kExtended | Frame::kRemote;
  EXPECT_EQ(rx.on_frame(rtr, 2360), E2EStatus::kBadCrc);
  Frame c15 = protected_frame(6);
  c15.data[1] = static_cast<std::uint8_t>(c15.data[1] | 0x0F);
  c15.data[0] = e2e_crc(kDataId, c15.data);
  EXPECT_EQ(rx.on_frame(c15, 2400), E2EStatus::kBadCrc);
  Frame wrong_data_id = protected_frame(6);
  e2e_protect(wrong_data_id, kDataId + 1, 6);
  EXPECT_EQ(rx.on_frame(wrong_data_id, 2450), E2EStatus::kBadCrc);
  const E2ECounters& c = rx.counters();
  EXPECT_EQ(c.bad_crc, 7U);
  EXPECT_EQ(c.crc_mismatch, 2U);
  EXPECT_EQ(c.wrong_dlc, 1U);
  EXPECT_EQ(c.wrong_id, 3U);
  EXPECT_EQ(c.invalid_counter, 1U);
  // Bad frames change nothing: the next good frame continues the sequence.
  EXPECT_EQ(rx.on_frame(protected_frame(6), 2500), E2EStatus::kOk);
  EXPECT_EQ(rx.last_ok_us(), 2500U);
}

TEST(E2eReceiver, NoNewDataThenTimeoutAtTheAbsoluteDeadline) {
  E2EReceiver rx = make_receiver(2, 10000, 1000);
  // Nothing yet: the deadline counts from configure().
  EXPECT_EQ(rx.poll(1000), E2EStatus::kNoNewData);
  EXPECT_EQ(rx.poll(10999), E2EStatus::kNoNewData);
  EXPECT_EQ(rx.poll(11000), E2EStatus::kTimeout);
  EXPECT_EQ(rx.on_frame(protected_frame(0), 20000), E2EStatus::kOk);
  EXPECT_EQ(rx.deadline_us(), 30000U);
  EXPECT_EQ(rx.poll(20001), E2EStatus::kOk);
  EXPECT_EQ(rx.poll(29999), E2EStatus::kNoNewData);
  EXPECT_FALSE(rx.timed_out(29999));
  EXPECT_EQ(rx.poll(30000), E2EStatus::kTimeout) << "last OK + timeout_us, inclusive";
  EXPECT_EQ(rx.poll(31000), E2EStatus::kTimeout);
  // Repeats and corrupt frames do not end a timeout.
  EXPECT_EQ(rx.on_frame(protected_frame(0), 32000), E2EStatus::kRepeated);
  Frame corrupt = protected_frame(1);
  corrupt.data[7] ^= 1;
  EXPECT_EQ(rx.on_frame(corrupt, 32100), E2EStatus::kBadCrc);
  EXPECT_EQ(rx.poll(32200), E2EStatus::kTimeout);
  EXPECT_EQ(rx.on_frame(protected_frame(1), 33000), E2EStatus::kOk);
  EXPECT_EQ(rx.poll(33001), E2EStatus::kOk);
  const E2ECounters& c = rx.counters();
  EXPECT_EQ(c.timeout, 4U);
  EXPECT_EQ(c.timeout_events, 2U);
  EXPECT_EQ(c.no_new_data, 3U);
}

TEST(E2eReceiver, MaxDeltaIsClampedToTheCounterRange) {
  E2EReceiver rx;
  rx.configure(kId, kDataId, E2EReceiverConfig{0, 100}, 0);
  EXPECT_EQ(rx.config().max_delta_counter, 1);
  rx.configure(kId, kDataId, E2EReceiverConfig{200, 100}, 0);
  EXPECT_EQ(rx.config().max_delta_counter, 14);
}

}  // namespace

namespace {

TEST(E2eReceiverDeadline, AnEndlessTimeoutDoesNotWrapAround) {
  using namespace boomrt::can;
  E2EReceiver rx;
  rx.configure(0x08FF1081U, 0xFF10, E2EReceiverConfig{2, ~std::uint64_t{0}}, 5000);
  EXPECT_EQ(rx.deadline_us(), ~std::uint64_t{0});
  EXPECT_EQ(rx.poll(1'000'000'000), E2EStatus::kNoNewData);
}

}  // namespace
