// The HIL fault matrix's cases on the host, deterministically: boomrt sim in
// lockstep with the ECU as a loop of its own at 100 Hz (a phase offset, seeded
// wake-up jitter and skipped releases: the guest's conditions) and the guest's
// machine file. Each failure the matrix showed in the emulator reproduces here
// without the fixes: a joint driven half a radian off its path while the ECU reported
// RUN, an interrupted move that never resumed, an angle jump detected late (or
// accepted), a joint lost after a recovery.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json_read.hpp"
#include "run_cli.hpp"

namespace {

using boomrt::test::run_cli;
using boomrt::test::unique_temp;
using json = boomrt::test::Json;
using boomrt::test::parse_json;

// The fault matrix's bounds (tests/hil/fault-matrix/guest-fault-matrix.sh).
constexpr double kPathTol = 0.10;  // [rad or m] off the operator's path while RUN
constexpr double kEndTol = 0.05;   // [rad or m] from the set point at the end, in RUN

struct Timing {
  int phase_us, jitter_us;
  double skip_rate;
  int seed;
  int frame_gap_us = 0;  // the boom node's frames this far apart: ticks inside a sample
};

// Where the ECU's releases fall against the plant's periods: late (ticks see 0 or 2
// samples), mid-period with wide jitter, just after the plant's samples.
// The last two put ECU ticks between the frames of one sample (the guest's case:
// merged newest-per-id, such drains lost most samples).
const Timing kTimings[] = {{9000, 2000, 0.01, 1},       {9000, 2000, 0.01, 3},      {5000, 4000, 0.01, 2},
                           {500, 2000, 0.01, 4},        {9500, 1000, 0.0, 5},       {1000, 500, 0.0, 6, 1200},
                           {2500, 2000, 0.01, 7, 1000}};

json run_case(const std::string& c, const Timing& t) {
  const std::string out = unique_temp(c);
  const std::vector<std::string> args = {
      "sim", "--rate", "100", "--config", BOOMRT_FM_MACHINE_FILE,
      "--scenario", std::string(BOOMRT_SOURCE_DIR) + "/tests/hil/fault-matrix/cases/" + c + ".toml",
      "--out", out, "--no-plots", "--json",
      "--ecu-phase-us", std::to_string(t.phase_us), "--ecu-jitter-us", std::to_string(t.jitter_us),
      "--ecu-skip-rate", std::to_string(t.skip_rate), "--seed", std::to_string(t.seed),
      "--frame-gap-us", std::to_string(t.frame_gap_us)};
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << boomrt::test::command_line(args) << "\n" << r.err;
  return parse_json(r.out);
}

std::string describe(const json& s) {
  std::string d = "transitions:";
  for (const json& e : s["ecu_counters"]["transitions"]) {
    d += " " + e["to"].get<std::string>() + "@" + std::to_string(e["t_s"].get<double>());
  }
  return d + " path " + std::to_string(s["max_path_deviation_while_running"].get<double>()) + " end " +
         std::to_string(s["final_set_point_error"].get<double>());
}

// Sensor silence, a frozen alive counter, a counter jump, corrupt CRCs, the bus down,
// the chassis tilt sensor silent: HOLD, RUN again, the interrupted move resumed to its
// set point, never a FAULT.
class StaleInputCase : public ::testing::TestWithParam<std::string> {};

TEST_P(StaleInputCase, HoldsThenResumesTheMoveAndArrivesWithoutAFault) {
  for (const Timing& t : kTimings) {
    const json s = run_case(GetParam(), t);
    SCOPED_TRACE("phase " + std::to_string(t.phase_us) + " us, seed " + std::to_string(t.seed) + ": " + describe(s));
    const json& c = s["ecu_counters"];
    EXPECT_EQ(c["faults"].get<double>(), 0);
    EXPECT_GE(c["holds"].get<double>(), 1);
    EXPECT_EQ(c["recoveries"].get<double>(), c["holds"].get<double>());
    EXPECT_GE(c["moves_resumed"].get<double>(), 1) << "the interrupted move never resumed";
    EXPECT_EQ(s["ecu_final_mode"], "run");
    EXPECT_LE(s["max_path_deviation_while_running"].get<double>(), kPathTol);
    EXPECT_LE(s["final_set_point_error"].get<double>(), kEndTol);
    EXPECT_EQ(c["estimator_rejected_jump"].get<double>(), 0) << "a sample was refused as a jump";
    // Samples are lost only to the fault: 30 periods of 5 joints, and the ticks of two
    // loops that see none (at most every other one).
    EXPECT_LT(c["estimator_missed"].get<double>(), 0.55 * 5 * 300 + 5 * 40);
  }
}

// The tilt sensor's silence holds for the attitude (cause 10 from the HOLD) within the
// guest file's [sensors.tilt] timeout + hold_after (0.1 + 0.03 s) of its last frame
// (at most one 10 ms period before the fault), a late wake-up and a skipped release.
TEST(FaultMatrixTwoLoops, TiltSilenceHoldsForTheAttitudeOnTime) {
  for (const Timing& t : kTimings) {
    const json s = run_case("tilt-silence", t);
    SCOPED_TRACE("seed " + std::to_string(t.seed) + ": " + describe(s));
    double hold_t = -1;
    for (const json& e : s["ecu_counters"]["transitions"]) {
      if (e["to"] == "HOLD" && hold_t < 0) {
        hold_t = e["t_s"].get<double>();
        EXPECT_EQ(e["cause"].get<double>(), 10);
      }
    }
    const double start = s["faults"][0]["start_s"].get<double>();
    ASSERT_GE(hold_t, start);
    EXPECT_LE(hold_t - start, 0.1 + 0.03 + 0.03);
    EXPECT_EQ(s["ecu_counters"]["attitude_holds"].get<double>(), 1);
  }
}

INSTANTIATE_TEST_SUITE_P(FaultMatrixTwoLoops, StaleInputCase,
                         ::testing::Values("sensor-silence", "frozen-counter", "counter-jump", "crc-corruption",
                                           "bus-down", "tilt-silence"),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param;
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

// Cases the ECU must ride through: no reaction, the move completes.
TEST(FaultMatrixTwoLoops, CommandFloodAndEcuStallLeaveTheMoveOnItsPath) {
  for (const char* c : {"command-flood", "ecu-stall"}) {
    for (const Timing& t : kTimings) {
      const json s = run_case(c, t);
      SCOPED_TRACE(std::string(c) + " seed " + std::to_string(t.seed) + ": " + describe(s));
      EXPECT_EQ(s["ecu_counters"]["faults"].get<double>(), 0);
      EXPECT_EQ(s["ecu_final_mode"], "run");
      EXPECT_LE(s["max_path_deviation_while_running"].get<double>(), kPathTol);
      EXPECT_LE(s["final_set_point_error"].get<double>(), kEndTol);
    }
  }
}

// A 0.3 rad jump with valid CRC and counter: HOLD within the stale time, FAULT cause 4
// max_rejects ticks (0.5 s at 100 Hz) after the first refused sample, never RUN again,
// and the boom never driven off its path meanwhile.
TEST(FaultMatrixTwoLoops, AnAngleJumpFaultsOnTimeAndTheFaultStaysLatched) {
  for (const Timing& t : kTimings) {
    const json s = run_case("angle-jump", t);
    SCOPED_TRACE("seed " + std::to_string(t.seed) + ": " + describe(s));
    double hold_t = -1, fault_t = -1;
    bool ran_after_fault = false;
    for (const json& e : s["ecu_counters"]["transitions"]) {
      const double at = e["t_s"].get<double>();
      if (e["to"] == "HOLD" && hold_t < 0) hold_t = at;
      if (e["to"] == "FAULT" && fault_t < 0) {
        fault_t = at;
        EXPECT_EQ(e["cause"].get<double>(), 4);
      }
      if (e["to"] == "RUN" && fault_t >= 0) ran_after_fault = true;
    }
    const double start = s["faults"][0]["start_s"].get<double>();
    ASSERT_GE(hold_t, start);
    EXPECT_LE(hold_t - start, 0.13);  // stale_after_ticks + 1 ticks, and a skipped release
    ASSERT_GE(fault_t, start) << "the jumped angle was never declared lost";
    EXPECT_LE(fault_t - start, 0.51);
    EXPECT_FALSE(ran_after_fault);
    EXPECT_EQ(s["ecu_final_mode"], "fault");
    EXPECT_LE(s["max_path_deviation_while_running"].get<double>(), kPathTol);
  }
}

}  // namespace
