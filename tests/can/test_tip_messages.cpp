// TipSetPoint and TipStatus: ids and data IDs, round trips in double and float at
// the extremes of every field, saturation, refused encodes, undefined enum values on
// the wire (counted, and never delivered by the dispatcher), routing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "boomrt/can/rx_dispatcher.hpp"

namespace {

using namespace boomrt::can;

// Half a step of the wire plus the scalar's own rounding at the largest value.
template <typename S>
double tolerance(double step, double largest) {
  return 0.5 * step + 2.0 * std::fabs(largest) * static_cast<double>(std::numeric_limits<S>::epsilon()) + 1e-12;
}

template <class M>
std::array<Frame, M::kSpec.frames> encode_ok(const typename M::Value& v, std::uint8_t counter) {
  std::array<Frame, M::kSpec.frames> f{};
  EXPECT_EQ(encode_all<M>(v, counter, CanAddressing{}, f), EncodeStatus::kOk);
  return f;
}

template <class M>
typename M::Value decode_all(const std::array<Frame, M::kSpec.frames>& frames, DecodeStatus want) {
  typename M::Value v{};
  for (const Frame& f : frames) {
    FrameInfo info;
    EXPECT_EQ(decode<M>(f, CanAddressing{}, v, info), want) << std::hex << f.id;
  }
  return v;
}

// Rewrites raw bits of a frame as a foreign encoder would and re-protects it.
void put_foreign(Frame& f, const SignalSpec& s, std::uint64_t raw, std::uint16_t data_id) {
  put_bits(f.data, s.start_bit, s.length, raw);
  e2e_protect(f, data_id, alive_counter(f));
}

TEST(TipSetPoint, SpecIdsAndDataIds) {
  using M = TipSetPointMessage<double>;
  EXPECT_EQ(M::kSpec.group_extension, 0x60);
  EXPECT_EQ(M::kSpec.frames, 3);
  EXPECT_EQ(M::kSpec.sender, Sender::kOperator);
  for (unsigned k = 0; k < 3; ++k) {
    EXPECT_EQ(data_id(M::kSpec, k), 0xFF60 + k);
    EXPECT_EQ(frame_id(M::kSpec, CanAddressing{}, k), 0x0CFF6082U + (k << 8));
  }
  using T = TipStatusMessage<double>;
  EXPECT_EQ(T::kSpec.group_extension, 0x63);
  EXPECT_EQ(T::kSpec.frames, 2);
  EXPECT_EQ(T::kSpec.sender, Sender::kEcu);
  EXPECT_EQ(frame_id(T::kSpec, CanAddressing{}, 0), 0x10FF6380U);
  EXPECT_EQ(frame_id(T::kSpec, CanAddressing{}, 1), 0x10FF6480U);
  EXPECT_EQ(data_id(T::kSpec, 1), 0xFF64);
  // The two blocks sit where nothing else is, for any joint count the set supports.
  for (unsigned g = 0; g < 256; ++g) {
    const MessageKind k = message_kind<30>(static_cast<std::uint8_t>(g));
    EXPECT_EQ(k == MessageKind::kTipSetPoint, g >= 0x60 && g <= 0x62) << g;
    EXPECT_EQ(k == MessageKind::kTipStatus, g >= 0x63 && g <= 0x64) << g;
  }
  EXPECT_STREQ(to_string(MessageKind::kTipSetPoint), "TipSetPoint");
  EXPECT_STREQ(to_string(MessageKind::kTipStatus), "TipStatus");
}

TEST(TipSetPoint, ModeNamesAndWireValues) {
  EXPECT_STREQ(to_string(TipMode::kStable), "stable");
  EXPECT_STREQ(to_string(TipMode::kNearest), "nearest");
  EXPECT_STREQ(to_string(TipMode::kRebalance), "rebalance");
  TipMode m = TipMode::kStable;
  for (std::uint8_t raw = 0; raw <= 2; ++raw) {
    ASSERT_TRUE(tip_mode_from(raw, m));
    EXPECT_EQ(static_cast<std::uint8_t>(m), raw);
  }
  m = TipMode::kNearest;
  for (unsigned raw = 3; raw < 256; ++raw) EXPECT_FALSE(tip_mode_from(static_cast<std::uint8_t>(raw), m));
  EXPECT_EQ(m, TipMode::kNearest) << "an undefined value leaves the output alone";
}

template <typename S>
void round_trip_tip_set_point() {
  using M = TipSetPointMessage<S>;
  const double tol = tolerance<S>(1e-5, 83.88608);
  struct Case {
    std::array<double, 3> tip;
    double move_time;
    std::uint8_t sequence;
    TipMode mode;
  };
  const Case cases[] = {
      {{-83.88608, 83.88607, 0.0}, 65.535, 255, TipMode::kStable},
      {{83.88607, -83.88608, -83.88608}, 0.0, 0, TipMode::kNearest},
      {{4.123456, -1.00001, 83.88607}, 12.345, 17, TipMode::kRebalance},
  };
  for (const Case& c : cases) {
    TipSetPoint<S> v;
    for (std::size_t i = 0; i < 3; ++i) v.tip_truck_m[i] = static_cast<S>(c.tip[i]);
    v.move_time_s = static_cast<S>(c.move_time);
    v.sequence = c.sequence;
    v.mode = c.mode;
    const auto frames = encode_ok<M>(v, 9);
    for (unsigned k = 0; k < 3; ++k) {
      EXPECT_EQ(parse_id(frames[k].id).priority, 3U);
      EXPECT_EQ(alive_counter(frames[k]), 9U) << "one counter per sample";
    }
    const TipSetPoint<S> back = decode_all<M>(frames, DecodeStatus::kOk);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(back.tip_truck_m[i], c.tip[i], tol) << i;
    EXPECT_NEAR(back.move_time_s, c.move_time, tolerance<S>(1e-3, 65.535));
    EXPECT_EQ(back.sequence, c.sequence);
    EXPECT_EQ(back.mode, c.mode);
  }
}

TEST(TipSetPoint, RoundTripsAtTheExtremesInDoubleAndFloat) {
  round_trip_tip_set_point<double>();
  round_trip_tip_set_point<float>();
}

TEST(TipSetPoint, OutOfRangeSaturatesNaNAndUndefinedModesAreRefusedAndCounted) {
  using M = TipSetPointMessage<double>;
  TipSetPoint<double> v;
  v.tip_truck_m = {100.0, -1e30, 2.0};
  v.move_time_s = -1.0;
  std::array<Frame, 3> f{};
  EXPECT_EQ(encode_all<M>(v, 0, CanAddressing{}, f), EncodeStatus::kSaturated);
  const TipSetPoint<double> back = decode_all<M>(f, DecodeStatus::kOk);
  EXPECT_NEAR(back.tip_truck_m[0], 83.88607, 1e-9);
  EXPECT_NEAR(back.tip_truck_m[1], -83.88608, 1e-9);
  EXPECT_EQ(back.move_time_s, 0.0);
  v.move_time_s = 70.0;
  EXPECT_EQ(encode<M>(v, 0, 1, CanAddressing{}, f[0]), EncodeStatus::kSaturated);

  CodecCounters counters;
  Frame untouched;
  untouched.id = 0x123;
  v = TipSetPoint<double>{};
  v.tip_truck_m[2] = NAN;
  EXPECT_EQ(encode<M>(v, 2, 1, CanAddressing{}, untouched, counters), EncodeStatus::kRefusedNaN);
  v = TipSetPoint<double>{};
  v.mode = static_cast<TipMode>(3);
  EXPECT_EQ(encode<M>(v, 0, 1, CanAddressing{}, untouched, counters), EncodeStatus::kRefusedValue);
  EXPECT_EQ(encode_all<M>(v, 1, CanAddressing{}, f), EncodeStatus::kRefusedValue);
  EXPECT_EQ(untouched.id, 0x123U) << "a refused encode writes no frame";
  EXPECT_EQ(counters.encode_refused_nan, 1U);
  EXPECT_EQ(counters.encode_refused_value, 1U);
  EXPECT_EQ(counters.encoded, 0U);
  EXPECT_STREQ(to_string(EncodeStatus::kRefusedValue), "refused-value");
}

TEST(TipSetPoint, AnUndefinedModeOnTheWireIsOutOfRangeAndCounted) {
  using M = TipSetPointMessage<double>;
  const auto good = encode_ok<M>(TipSetPoint<double>{}, 4);
  for (std::uint64_t raw = 3; raw < 8; ++raw) {
    Frame f = good[0];
    put_foreign(f, M::kMode, raw, data_id(M::kSpec, 0));
    TipSetPoint<double> v;
    FrameInfo info;
    CodecCounters c;
    EXPECT_EQ(decode<M>(f, CanAddressing{}, v, info, c), DecodeStatus::kOutOfRange) << raw;
    EXPECT_EQ(c.decode_out_of_range, 1U);
    TipMode m = TipMode::kStable;
    EXPECT_TRUE(tip_mode_from(static_cast<std::uint8_t>(v.mode), m)) << "the stand-in is a defined mode";
  }
  // A raw move time or coordinate the bits hold but the range does not: none here
  // (the ranges fill the bits), so the mode is the only field a sender can get wrong.
  EXPECT_EQ(M::kTip[0].min, -83.88608);
  EXPECT_EQ(M::kMoveTime.max, 65.535);
}

TEST(TipStatus, NamesOfEveryValue) {
  const char* const states[] = {"idle", "searching", "planning", "moving", "arrived", "refused"};
  for (std::uint8_t i = 0; i <= kTipStateMax; ++i) EXPECT_STREQ(to_string(static_cast<TipState>(i)), states[i]);
  const char* const refusals[] = {"none",        "not-running", "invalid-target", "below-ground",
                                  "out-of-reach", "joint-limit", "clearance",      "unsupported",
                                  "superseded",  "reference-refused", "overload", "cannot-hold-tip"};
  for (std::uint8_t i = 0; i <= kTipRefusalMax; ++i) {
    EXPECT_STREQ(to_string(static_cast<TipRefusal>(i)), refusals[i]);
  }
  const char* const paths[] = {"none", "direct", "retract-first", "retract-raise-slew", "along-family"};
  for (std::uint8_t i = 0; i <= kTipPathMax; ++i) EXPECT_STREQ(to_string(static_cast<TipPath>(i)), paths[i]);
}

template <typename S>
void round_trip_tip_status() {
  using M = TipStatusMessage<S>;
  for (unsigned i = 0; i <= kTipRefusalMax; ++i) {
    TipStatus<S> v;
    v.sequence = static_cast<std::uint8_t>(i * 25);
    v.mode = static_cast<TipMode>(i % (kTipModeMax + 1U));
    v.state = static_cast<TipState>(i % (kTipStateMax + 1U));
    v.refusal = static_cast<TipRefusal>(i);
    v.path = static_cast<TipPath>(i % (kTipPathMax + 1U));
    v.path_meets_warning = (i % 2) == 0;
    v.segments_left = static_cast<std::uint8_t>(i == kTipRefusalMax ? 15 : i);
    const bool high = (i % 2) == 1;
    v.min_load_ratio = static_cast<S>(high ? 1.0 : 0.0);
    v.naive_min_load_ratio = static_cast<S>(high ? 0.0 : 0.4321);
    v.cop_margin_m = static_cast<S>(high ? 32.767 : -32.768);
    v.path_min_margin_m = static_cast<S>(high ? -32.768 : 0.123);
    const auto frames = encode_ok<M>(v, static_cast<std::uint8_t>(i));
    for (const Frame& f : frames) EXPECT_EQ(parse_id(f.id).priority, 4U);
    const TipStatus<S> back = decode_all<M>(frames, DecodeStatus::kOk);
    EXPECT_EQ(back.sequence, v.sequence);
    EXPECT_EQ(back.mode, v.mode);
    EXPECT_EQ(back.state, v.state);
    EXPECT_EQ(back.refusal, v.refusal);
    EXPECT_EQ(back.path, v.path);
    EXPECT_EQ(back.path_meets_warning, v.path_meets_warning);
    EXPECT_EQ(back.segments_left, v.segments_left);
    EXPECT_NEAR(back.min_load_ratio, v.min_load_ratio, tolerance<S>(1e-4, 1.0));
    EXPECT_NEAR(back.naive_min_load_ratio, v.naive_min_load_ratio, tolerance<S>(1e-4, 1.0));
    EXPECT_NEAR(back.cop_margin_m, v.cop_margin_m, tolerance<S>(1e-3, 32.768));
    EXPECT_NEAR(back.path_min_margin_m, v.path_min_margin_m, tolerance<S>(1e-3, 32.768));
  }
}

TEST(TipStatus, RoundTripsEveryEnumValueAndTheRangeEndsInDoubleAndFloat) {
  round_trip_tip_status<double>();
  round_trip_tip_status<float>();
}

TEST(TipStatus, OutOfRangeSaturatesAndUndefinedEnumsAreRefused) {
  using M = TipStatusMessage<float>;
  std::array<Frame, 2> f{};
  TipStatus<float> v;
  v.segments_left = 16;
  EXPECT_EQ(encode_all<M>(v, 0, CanAddressing{}, f), EncodeStatus::kSaturated);
  EXPECT_EQ(decode_all<M>(f, DecodeStatus::kOk).segments_left, 15);
  v = TipStatus<float>{};
  v.min_load_ratio = 1.5F;
  v.cop_margin_m = -40.0F;
  v.path_min_margin_m = 1e30F;
  EXPECT_EQ(encode_all<M>(v, 0, CanAddressing{}, f), EncodeStatus::kSaturated);
  const TipStatus<float> back = decode_all<M>(f, DecodeStatus::kOk);
  EXPECT_FLOAT_EQ(back.min_load_ratio, 1.0F);
  EXPECT_FLOAT_EQ(back.cop_margin_m, -32.768F);
  EXPECT_FLOAT_EQ(back.path_min_margin_m, 32.767F);
  v = TipStatus<float>{};
  v.naive_min_load_ratio = NAN;
  EXPECT_EQ(encode_all<M>(v, 0, CanAddressing{}, f), EncodeStatus::kRefusedNaN);

  const auto set_undefined = [](TipStatus<float>& s, int which) {
    if (which == 0) s.state = static_cast<TipState>(kTipStateMax + 1);
    if (which == 1) s.refusal = static_cast<TipRefusal>(kTipRefusalMax + 1);
    if (which == 2) s.mode = static_cast<TipMode>(kTipModeMax + 1);
    if (which == 3) s.path = static_cast<TipPath>(kTipPathMax + 1);
  };
  for (int which = 0; which < 4; ++which) {
    TipStatus<float> bad;
    set_undefined(bad, which);
    CodecCounters c;
    Frame out;
    out.id = 0x321;
    EXPECT_EQ(encode<M>(bad, 0, 0, CanAddressing{}, out, c), EncodeStatus::kRefusedValue) << which;
    EXPECT_EQ(out.id, 0x321U);
    EXPECT_EQ(c.encode_refused_value, 1U);
  }
}

TEST(TipStatus, UndefinedEnumValuesOnTheWireAreOutOfRangeAndCounted) {
  using M = TipStatusMessage<double>;
  const auto good = encode_ok<M>(TipStatus<double>{}, 2);
  struct Field {
    const SignalSpec& spec;
    std::uint64_t first_undefined;
  };
  const Field fields[] = {{M::kState, kTipStateMax + 1U},
                          {M::kRefusal, kTipRefusalMax + 1U},
                          {M::kMode, kTipModeMax + 1U},
                          {M::kPath, kTipPathMax + 1U}};
  CodecCounters c;
  unsigned expected = 0;
  for (const Field& fd : fields) {
    for (std::uint64_t raw = fd.first_undefined; raw < (1U << fd.spec.length); ++raw) {
      Frame f = good[0];
      put_foreign(f, fd.spec, raw, data_id(M::kSpec, 0));
      TipStatus<double> v;
      FrameInfo info;
      EXPECT_EQ(decode<M>(f, CanAddressing{}, v, info, c), DecodeStatus::kOutOfRange) << raw;
      ++expected;
      EXPECT_LE(static_cast<unsigned>(v.state), kTipStateMax);
      EXPECT_LE(static_cast<unsigned>(v.refusal), kTipRefusalMax);
      EXPECT_LE(static_cast<unsigned>(v.mode), kTipModeMax);
      EXPECT_LE(static_cast<unsigned>(v.path), kTipPathMax);
    }
  }
  EXPECT_EQ(c.decode_out_of_range, expected);
  // A load ratio above 1 from a foreign sender: clamped, out of range.
  Frame f = good[1];
  put_foreign(f, M::kNaiveMinLoadRatio, 10001, data_id(M::kSpec, 1));
  TipStatus<double> v;
  FrameInfo info;
  EXPECT_EQ(decode<M>(f, CanAddressing{}, v, info), DecodeStatus::kOutOfRange);
  EXPECT_DOUBLE_EQ(v.naive_min_load_ratio, 1.0);
}

class TipDispatch : public ::testing::Test {
 protected:
  void SetUp() override { rx.configure(CanAddressing{}, RxConfig{}, 0); }
  RxDispatcher<float, 4> rx;  // the tip messages do not depend on the joint count
};

TEST_F(TipDispatch, TipSetPointFromTheOperatorArrivesWholeWithTheOperatorCommandTimeout) {
  TipSetPoint<float> sp;
  sp.tip_truck_m = {-3.5F, 2.25F, 9.75F};
  sp.move_time_s = 8.5F;
  sp.sequence = 42;
  sp.mode = TipMode::kRebalance;
  const auto f = encode_ok<TipSetPointMessage<float>>(sp, 6);
  for (unsigned k = 0; k < f.size(); ++k) {
    const DispatchResult r = rx.dispatch(f[k], 100 + k);
    EXPECT_EQ(r.kind, MessageKind::kTipSetPoint);
    EXPECT_EQ(r.frame_index, k);
    EXPECT_EQ(r.e2e, E2EStatus::kOk);
    EXPECT_EQ(r.sample_complete, k + 1 == f.size());
  }
  const TipSetPoint<float>& got = rx.tip_set_point().value();
  EXPECT_NEAR(got.tip_truck_m[0], -3.5F, 1e-5);
  EXPECT_NEAR(got.tip_truck_m[2], 9.75F, 1e-5);
  EXPECT_EQ(got.sequence, 42);
  EXPECT_EQ(got.mode, TipMode::kRebalance);
  EXPECT_EQ(rx.tip_set_point().poll(200), E2EStatus::kOk);
  const RxConfig defaults{};
  EXPECT_EQ(rx.tip_set_point().poll(100 + defaults.operator_command.timeout_us - 1), E2EStatus::kNoNewData);
  EXPECT_EQ(rx.tip_set_point().poll(102 + defaults.operator_command.timeout_us), E2EStatus::kTimeout);
  // From the ECU's address it is not the operator's.
  Frame spoof = f[0];
  spoof.id = make_id(3, ge::kTipSetPoint, CanAddressing{}.ecu_source_address);
  EXPECT_EQ(rx.dispatch(spoof, 300).kind, MessageKind::kNone);
  EXPECT_EQ(rx.counters().foreign_source, 1U);
}

TEST_F(TipDispatch, ARequestWithAnUndefinedModeIsDroppedAndCountedNeverDelivered) {
  using M = TipSetPointMessage<float>;
  auto f = encode_ok<M>(TipSetPoint<float>{}, 3);
  put_foreign(f[0], M::kMode, 7, data_id(M::kSpec, 0));
  for (unsigned k = 0; k < f.size(); ++k) {
    const DispatchResult r = rx.dispatch(f[k], 10 + k);
    EXPECT_EQ(r.kind, MessageKind::kTipSetPoint);
    EXPECT_FALSE(r.sample_complete) << k;
    if (k == 0) {
      EXPECT_EQ(r.decode, DecodeStatus::kOutOfRange);
    }
  }
  EXPECT_FALSE(rx.tip_set_point().has_value());
  EXPECT_EQ(rx.tip_set_point().out_of_range_dropped(), 1U);
  EXPECT_EQ(rx.codec_counters().decode_out_of_range, 1U);
  EXPECT_EQ(rx.tip_set_point().poll(20), E2EStatus::kNoNewData);
  // The next good request is delivered.
  TipSetPoint<float> good;
  good.sequence = 1;
  good.mode = TipMode::kNearest;
  for (const Frame& x : encode_ok<M>(good, 4)) rx.dispatch(x, 30);
  ASSERT_TRUE(rx.tip_set_point().has_value());
  EXPECT_EQ(rx.tip_set_point().value().mode, TipMode::kNearest);
  EXPECT_EQ(rx.tip_set_point().out_of_range_dropped(), 1U);
}

TEST_F(TipDispatch, TipStatusFromTheEcuIsRoutedAndAnUndefinedStateIsDropped) {
  using M = TipStatusMessage<float>;
  TipStatus<float> s;
  s.sequence = 42;
  s.state = TipState::kMoving;
  s.path = TipPath::kRetractRaiseSlew;
  s.segments_left = 3;
  s.cop_margin_m = 0.75F;
  auto f = encode_ok<M>(s, 11);
  for (unsigned k = 0; k < f.size(); ++k) {
    const DispatchResult r = rx.dispatch(f[k], 50 + k);
    EXPECT_EQ(r.kind, MessageKind::kTipStatus);
    EXPECT_EQ(r.sample_complete, k + 1 == f.size());
  }
  ASSERT_TRUE(rx.tip_status().has_value());
  EXPECT_EQ(rx.tip_status().value().state, TipState::kMoving);
  EXPECT_EQ(rx.tip_status().value().path, TipPath::kRetractRaiseSlew);
  EXPECT_EQ(rx.tip_status().value().segments_left, 3);
  EXPECT_NEAR(rx.tip_status().value().cop_margin_m, 0.75F, 1e-6);
  const RxConfig defaults{};
  EXPECT_EQ(rx.tip_status().poll(52), E2EStatus::kOk);
  EXPECT_EQ(rx.tip_status().poll(51 + defaults.heartbeat.timeout_us), E2EStatus::kTimeout);

  s.state = TipState::kArrived;
  f = encode_ok<M>(s, 12);
  put_foreign(f[0], M::kState, 6, data_id(M::kSpec, 0));
  for (const Frame& x : f) EXPECT_FALSE(rx.dispatch(x, 60).sample_complete);
  EXPECT_EQ(rx.tip_status().value().state, TipState::kMoving) << "the last good status stays";
  EXPECT_EQ(rx.tip_status().out_of_range_dropped(), 1U);
}

}  // namespace
