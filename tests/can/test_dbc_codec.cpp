// The C++ codec against config/boomrt.dbc, the description users load into their
// own tools: the DBC is parsed here, and for thousands of random values of every
// signal of every message the encoder must put exactly the DBC's bits in place
// and the decoder must read the DBC's bits back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "dbc_bindings.hpp"
#include "dbc_parser.hpp"
#include "reference_crc.hpp"

namespace {

using namespace boomrt;
using namespace boomrt::can;
namespace dbc = boomrt::test::dbc;

constexpr int kTrials = 5000;

const dbc::Database& database() {
  static dbc::Database db;
  static bool loaded = false;
  if (!loaded) {
    std::string error;
    const bool ok = dbc::parse_file(std::string(BOOMRT_SOURCE_DIR) + "/config/boomrt.dbc", db, error);
    EXPECT_TRUE(ok) << error;
    EXPECT_EQ(db.messages.size(), 27U) << "N = 5: 3 + 3 + 3 joint frames, 4 set-point frames, 3 + 2 tip frames, 9 others";
    loaded = true;
  }
  return db;
}

bool is_e2e_signal(const dbc::Signal& s) { return s.name == "CRC" || s.name == "AliveCounter"; }

bool is_integer_signal(const dbc::Signal& s) {
  return s.factor == 1.0 && s.offset == 0.0;
}

std::uint16_t dbc_data_id(const dbc::Message& m) {
  return static_cast<std::uint16_t>(std::stoul(m.attributes.at("E2EDataID")));
}

// A random raw value the DBC allows for a signal (an enum's listed values only).
std::int64_t random_raw(const dbc::Signal& s, std::mt19937_64& rng) {
  if (!s.values.empty()) {
    std::uniform_int_distribution<std::size_t> pick(0, s.values.size() - 1);
    auto it = s.values.begin();
    std::advance(it, static_cast<long>(pick(rng)));
    return it->first;
  }
  std::uniform_int_distribution<std::int64_t> d(dbc::raw_min(s), dbc::raw_max(s));
  return d(rng);
}

TEST(DbcCodec, DbcDescribesExactlyTheCppMessageSet) {
  const auto& db = database();
  const auto bindings = test::make_dbc_bindings();
  ASSERT_EQ(db.messages.size(), 27U);
  ASSERT_EQ(db.messages.size(), bindings.size());
  std::set<std::uint32_t> ids;
  for (const auto& m : db.messages) {
    SCOPED_TRACE(m.name);
    ASSERT_TRUE(bindings.count(m.name)) << "no C++ message for DBC message " << m.name;
    const auto& b = bindings.at(m.name);
    EXPECT_TRUE(m.extended()) << "bit 31 marks a 29-bit id";
    EXPECT_EQ(m.id29(), b.id29);
    EXPECT_TRUE(ids.insert(m.id29()).second);
    EXPECT_EQ(m.dlc, 8U);
    ASSERT_TRUE(m.attributes.count("E2EDataID"));
    EXPECT_EQ(dbc_data_id(m), b.data_id);
    EXPECT_EQ(m.attributes.at("VFrameFormat"), "1");
    // J1939 layout of the id: proprietary B, source address of the sender node.
    const J1939Id id = parse_id(m.id29());
    EXPECT_EQ(id.pdu_format(), 0xFF);
    const CanAddressing a{};
    EXPECT_EQ(id.source_address, m.sender == "ECU"        ? a.ecu_source_address
                                 : m.sender == "OPERATOR" ? a.operator_source_address
                                                          : a.boom_sensor_source_address);
    const dbc::Signal* crc = m.signal("CRC");
    const dbc::Signal* counter = m.signal("AliveCounter");
    ASSERT_NE(crc, nullptr);
    ASSERT_NE(counter, nullptr);
    EXPECT_EQ(crc->start_bit, 0U);
    EXPECT_EQ(crc->length, 8U);
    EXPECT_EQ(counter->start_bit, 8U);
    EXPECT_EQ(counter->length, 4U);
    EXPECT_EQ(counter->max, 14.0);
    std::uint64_t used = 0;
    for (const auto& s : m.signals) {
      SCOPED_TRACE(s.name);
      EXPECT_TRUE(s.little_endian) << "boomrt uses Intel byte order throughout";
      const std::uint64_t mask = ((s.length == 64 ? 0ULL : (1ULL << s.length)) - 1ULL) << s.start_bit;
      EXPECT_EQ(used & mask, 0U) << "overlapping signals";
      used |= mask;
      if (is_e2e_signal(s)) continue;
      EXPECT_TRUE(b.signals.count(s.name)) << "DBC signal without a C++ field";
      // The physical range must fit the raw bits.
      const std::int64_t lo = s.is_signed ? -(std::int64_t{1} << (s.length - 1)) : 0;
      const std::int64_t hi = s.is_signed ? (std::int64_t{1} << (s.length - 1)) - 1
                                          : (std::int64_t{1} << s.length) - 1;
      EXPECT_GE(dbc::raw_min(s), lo);
      EXPECT_LE(dbc::raw_max(s), hi);
    }
    for (const auto& [name, _] : b.signals) {
      EXPECT_NE(m.signal(name), nullptr) << "C++ field " << name << " missing from the DBC";
    }
  }
  // The brief's ranges and resolutions, read from the DBC.
  const auto* turntable = db.message("JointPositions0")->signal("TurntablePosition");
  EXPECT_LE(turntable->factor, 1e-5);
  EXPECT_LE(turntable->min, -0.3);
  EXPECT_GE(turntable->max, 6.5);
  const auto* effort = db.message("JointCommands0")->signal("TurntableEffort");
  EXPECT_LE(effort->factor, 1.0);
  EXPECT_GE(effort->max, 500e3);
  EXPECT_LE(effort->min, -500e3);
  // Measured efforts: the default boom's 2e5 N m with room, same scale as the commands.
  for (const char* m : {"JointEfforts0", "JointEfforts1", "JointEfforts2"}) {
    SCOPED_TRACE(m);
    ASSERT_NE(db.message(m), nullptr);
    EXPECT_EQ(db.message(m)->attributes.at("GenMsgCycleTime"), "10");  // 100 Hz
    using Efforts = JointEffortsMessage<double, 5>;
    EXPECT_EQ(parse_id(db.message(m)->id29()).priority, Efforts::kSpec.priority);
  }
  const auto* measured = db.message("JointEfforts0")->signal("TurntableMeasuredEffort");
  EXPECT_EQ(measured->factor, effort->factor);
  EXPECT_GE(measured->max, 2.0 * 2e5);
  EXPECT_LE(measured->min, -2.0 * 2e5);
  EXPECT_EQ(db.message("JointEfforts1")->signal("ExtensionMeasuredEffort")->unit, "N");
  EXPECT_EQ(db.message("JointEfforts2")->signal("BucketMeasuredEffort")->start_bit, 16U);
  EXPECT_EQ(db.message("JointEfforts2")->signals.size(), 3U) << "odd N: the last frame has one joint";
  EXPECT_GE(db.message("WheelLoads")->signal("LoadFL")->max, 200e3);
  const double boom_weight_N = 1000.0 * 9.80665;
  EXPECT_GT(db.message("CgForce")->signal("ForceZ")->max, 3.0 * boom_weight_N);
  EXPECT_GT(db.message("CgMoment")->signal("MomentY")->max, 3.0 * boom_weight_N * 10.0);
}

TEST(DbcCodec, EncoderPutsEverySignalWhereTheDbcSays) {
  const auto& db = database();
  const auto bindings = test::make_dbc_bindings();
  ASSERT_EQ(db.messages.size(), 27U);
  std::mt19937_64 rng(0xB00D1ULL);
  std::uniform_int_distribution<int> counter_dist(0, 14);
  for (const auto& m : db.messages) {
    SCOPED_TRACE(m.name);
    const auto& b = bindings.at(m.name);
    std::uint64_t used = 0;
    for (const auto& s : m.signals) used |= ((s.length == 64 ? 0ULL : (1ULL << s.length)) - 1ULL) << s.start_bit;
    for (int trial = 0; trial < kTrials; ++trial) {
      test::AllValues v;
      std::map<std::string, double> physical;
      for (const auto& s : m.signals) {
        if (is_e2e_signal(s)) continue;
        double x;
        if (is_integer_signal(s)) {
          x = static_cast<double>(random_raw(s, rng));
        } else {
          std::uniform_real_distribution<double> d(s.min, s.max);
          x = d(rng);
        }
        physical[s.name] = x;
        b.signals.at(s.name).set(v, x);
      }
      const auto counter = static_cast<std::uint8_t>(counter_dist(rng));
      Frame f;
      ASSERT_EQ(b.encode(v, counter, CanAddressing{}, f), EncodeStatus::kOk);
      ASSERT_EQ(f.id, m.id29());
      ASSERT_TRUE(f.extended());
      ASSERT_FALSE(f.remote());
      ASSERT_EQ(f.dlc, 8);
      for (const auto& s : m.signals) {
        if (is_e2e_signal(s)) continue;
        const double x = physical[s.name];
        const auto expect = static_cast<std::int64_t>(std::llround((x - s.offset) / s.factor));
        ASSERT_EQ(dbc::raw_value(s, f.data.data()), expect) << s.name << " = " << x;
      }
      ASSERT_EQ(dbc::raw_value(*m.signal("AliveCounter"), f.data.data()), counter);
      ASSERT_EQ(dbc::raw_value(*m.signal("CRC"), f.data.data()),
                test::reference_e2e_crc(dbc_data_id(m), f.data.data()));
      std::uint64_t word = 0;
      for (int i = 7; i >= 0; --i) word = (word << 8) | f.data[static_cast<std::size_t>(i)];
      ASSERT_EQ(word & ~used, 0U) << "bits outside every DBC signal must be 0";
    }
  }
}

TEST(DbcCodec, DecoderReadsEverySignalWhereTheDbcSays) {
  const auto& db = database();
  const auto bindings = test::make_dbc_bindings();
  ASSERT_EQ(db.messages.size(), 27U);
  std::mt19937_64 rng(0xDEC0DEULL);
  std::uniform_int_distribution<int> counter_dist(0, 14);
  for (const auto& m : db.messages) {
    SCOPED_TRACE(m.name);
    const auto& b = bindings.at(m.name);
    for (int trial = 0; trial < kTrials; ++trial) {
      Frame f;
      f.id = m.id29();
      f.flags = Frame::kExtended;
      f.dlc = 8;
      std::map<std::string, std::int64_t> raws;
      for (const auto& s : m.signals) {
        if (is_e2e_signal(s)) continue;
        raws[s.name] = random_raw(s, rng);
        dbc::put_raw_value(s, raws[s.name], f.data.data());
      }
      const auto counter = static_cast<std::uint8_t>(counter_dist(rng));
      dbc::put_raw_value(*m.signal("AliveCounter"), counter, f.data.data());
      dbc::put_raw_value(*m.signal("CRC"), test::reference_e2e_crc(dbc_data_id(m), f.data.data()),
                         f.data.data());
      test::AllValues v;
      FrameInfo info;
      ASSERT_EQ(b.decode(f, CanAddressing{}, v, info), DecodeStatus::kOk);
      ASSERT_EQ(info.alive_counter, counter);
      for (const auto& s : m.signals) {
        if (is_e2e_signal(s)) continue;
        const double expect = static_cast<double>(raws[s.name]) * s.factor + s.offset;
        ASSERT_NEAR(b.signals.at(s.name).get(v), expect, 1e-9 * std::max(1.0, std::fabs(expect)))
            << s.name << " raw " << raws[s.name];
      }
    }
  }
}

TEST(DbcCodec, OutOfRangeValuesSaturateAtTheDbcLimitsAndAreReported) {
  const auto& db = database();
  const auto bindings = test::make_dbc_bindings();
  ASSERT_EQ(db.messages.size(), 27U);
  for (const auto& m : db.messages) {
    const auto& b = bindings.at(m.name);
    for (const auto& s : m.signals) {
      if (is_e2e_signal(s) || is_integer_signal(s) || s.length == 1) continue;
      SCOPED_TRACE(m.name + "." + s.name);
      const double span = s.max - s.min;
      for (const double x : {s.max + 0.1 * span, s.max + 1e30, HUGE_VAL}) {
        test::AllValues v;
        b.signals.at(s.name).set(v, x);
        Frame f;
        EXPECT_EQ(b.encode(v, 3, CanAddressing{}, f), EncodeStatus::kSaturated);
        EXPECT_EQ(dbc::raw_value(s, f.data.data()), dbc::raw_max(s));
      }
      for (const double x : {s.min - 0.1 * span, s.min - 1e30, -HUGE_VAL}) {
        test::AllValues v;
        b.signals.at(s.name).set(v, x);
        Frame f;
        EXPECT_EQ(b.encode(v, 3, CanAddressing{}, f), EncodeStatus::kSaturated);
        EXPECT_EQ(dbc::raw_value(s, f.data.data()), dbc::raw_min(s));
      }
      test::AllValues v;
      b.signals.at(s.name).set(v, std::nan(""));
      Frame f;
      f.id = 0x123;
      EXPECT_EQ(b.encode(v, 3, CanAddressing{}, f), EncodeStatus::kRefusedNaN);
      EXPECT_EQ(f.id, 0x123U) << "a refused encode writes no frame";
    }
  }
}

TEST(DbcCodec, RawValuesBeyondTheDbcRangeDecodeClampedAndReported) {
  const auto& db = database();
  const auto bindings = test::make_dbc_bindings();
  ASSERT_EQ(db.messages.size(), 27U);
  int checked = 0;
  for (const auto& m : db.messages) {
    const auto& b = bindings.at(m.name);
    for (const auto& s : m.signals) {
      if (is_e2e_signal(s)) continue;
      const std::int64_t bits_max = s.is_signed ? (std::int64_t{1} << (s.length - 1)) - 1
                                                : (std::int64_t{1} << s.length) - 1;
      // Enums: the first raw value with no VAL_ entry; numbers: raw beyond max.
      std::int64_t bad = dbc::raw_max(s) + 1;
      if (!s.values.empty()) {
        bad = 0;
        while (s.values.count(bad)) ++bad;
      }
      if (bad > bits_max) continue;  // the bits cannot hold an out-of-range value
      SCOPED_TRACE(m.name + "." + s.name);
      Frame f;
      f.id = m.id29();
      f.flags = Frame::kExtended;
      f.dlc = 8;
      dbc::put_raw_value(s, bad, f.data.data());
      dbc::put_raw_value(*m.signal("CRC"), test::reference_e2e_crc(dbc_data_id(m), f.data.data()),
                         f.data.data());
      test::AllValues v;
      FrameInfo info;
      EXPECT_EQ(b.decode(f, CanAddressing{}, v, info), DecodeStatus::kOutOfRange);
      const double got = b.signals.at(s.name).get(v);
      if (s.values.empty()) {
        EXPECT_NEAR(got, s.max, 1e-9 * std::max(1.0, s.max));
      } else {
        EXPECT_TRUE(s.values.count(static_cast<std::int64_t>(got))) << "decoded enum must be a listed value";
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(DbcCodec, EverySingleBitErrorIsCaughtByTheCrc) {
  const auto& db = database();
  const auto bindings = test::make_dbc_bindings();
  ASSERT_EQ(db.messages.size(), 27U);
  for (const auto& m : db.messages) {
    SCOPED_TRACE(m.name);
    const auto& b = bindings.at(m.name);
    test::AllValues v;
    Frame good;
    ASSERT_EQ(b.encode(v, 7, CanAddressing{}, good), EncodeStatus::kOk);
    for (unsigned bit = 0; bit < 64; ++bit) {
      Frame bad = good;
      bad.data[bit / 8] = static_cast<std::uint8_t>(bad.data[bit / 8] ^ (1U << (bit % 8)));
      FrameInfo info;
      EXPECT_EQ(b.decode(bad, CanAddressing{}, v, info), DecodeStatus::kBadCrc) << "bit " << bit;
    }
    // The same bytes under another message's id are checked with that message's
    // data ID: they pass only if the CRC happens to agree (1 in 256).
    for (const auto& other : db.messages) {
      if (other.name == m.name) continue;
      Frame moved = good;
      moved.id = other.id29();
      const auto& ob = bindings.at(other.name);
      test::AllValues w;
      FrameInfo info;
      const bool crc_agrees =
          test::reference_e2e_crc(dbc_data_id(other), moved.data.data()) == moved.data[0];
      const DecodeStatus st = ob.decode(moved, CanAddressing{}, w, info);
      if (crc_agrees) {
        EXPECT_TRUE(usable(st)) << other.name;
      } else {
        EXPECT_EQ(st, DecodeStatus::kBadCrc) << other.name;
      }
    }
  }
}

}  // namespace
