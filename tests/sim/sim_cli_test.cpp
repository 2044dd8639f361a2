// boomrt sim as a user runs it: the built-in scenarios closed loop over the
// in-process bus (plant and ECU exchanging only CAN frames), the files each run
// writes, scenario files and their errors, and the ECU's reaction to faults the
// boom's side injects.
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "json_read.hpp"
#include "run_cli.hpp"

namespace {

using boomrt::test::Json;
using boomrt::test::number_or_nan;
using boomrt::test::numbers;
using boomrt::test::read_json_file;
using boomrt::test::read_file;
using boomrt::test::run_cli;
using boomrt::test::unique_temp;
using boomrt::test::write_temp;

constexpr double kDeg = M_PI / 180.0;

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// A number of the summary at key (inside obj), null as NaN.
double number(const Json& obj, const char* key) { return number_or_nan(obj.at(key)); }

// The reaction to the scenario's first fault.
const Json& first_fault(const Json& summary) { return summary.at("faults").at(0); }

struct SimResult {
  int exit_code;
  std::string dir;
  Json summary;  // summary.json when the run succeeded
  std::string err;
};

// `boomrt sim --out DIR ARGS...`
SimResult sim(std::vector<std::string> args) {
  SimResult r;
  r.dir = unique_temp("sim");
  args.insert(args.begin(), {"sim", "--out", r.dir});
  const auto res = run_cli(args);
  r.exit_code = res.exit_code;
  r.err = res.err;
  if (r.exit_code == 0) r.summary = read_json_file(r.dir + "/summary.json");
  return r;
}

TEST(SimScenario, PaperSim1TurntableSettlesWithGravityCompensation) {
  const SimResult r = sim({"--scenario", "paper-sim1", "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.summary.at("scenario"), "paper-sim1");
  EXPECT_EQ(r.summary.at("controller"), "pd-gravity");
  const auto sp = numbers(r.summary.at("setpoint"));
  const auto fq = numbers(r.summary.at("final_q"));
  ASSERT_EQ(sp.size(), 5U);
  ASSERT_EQ(fq.size(), 5U);
  EXPECT_NEAR(sp[0], 1.0472, 1e-9);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(fq[i], sp[i], i == 3 ? 0.005 : 0.5 * kDeg) << "joint " << i + 1;
  }
  const double ts = number(r.summary, "settling_time_s");
  ASSERT_FALSE(std::isnan(ts)) << "did not settle";
  EXPECT_GT(ts, 1.0);  // 60 degrees at <= 0.5 rad/s cannot take less than 2 s of motion
  EXPECT_LT(ts, 6.0);
  EXPECT_EQ(numbers(r.summary.at("final_cg_wrench").at("force")).size(), 3U);  // final_cg_wrench.force
  EXPECT_EQ(numbers(r.summary.at("max_overshoot")).size(), 5U);
  EXPECT_EQ(r.summary.at("ecu_final_mode"), "run");
  // One CSV row per period: 8 s at 1 kHz plus the start.
  EXPECT_EQ(number(r.summary, "csv_rows"), 8001);
  EXPECT_TRUE(exists(r.dir + "/run.csv"));
  EXPECT_FALSE(exists(r.dir + "/run.csv.tmp"));
  EXPECT_FALSE(exists(r.dir + "/summary.json.tmp"));
}

TEST(SimScenario, PaperSim2UpperBoomSettles) {
  const SimResult r = sim({"--scenario", "paper-sim2", "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto sp = numbers(r.summary.at("setpoint"));
  const auto fq = numbers(r.summary.at("final_q"));
  ASSERT_EQ(fq.size(), 5U);
  EXPECT_NEAR(sp[2], 0.523599, 1e-9);
  EXPECT_NEAR(fq[2], sp[2], 0.5 * kDeg);
  EXPECT_FALSE(std::isnan(number(r.summary, "settling_time_s")));
}

TEST(SimScenario, PlainPdLeavesTheGravityErrorThatCompensationRemoves) {
  const SimResult pd = sim({"--scenario", "paper-sim2", "--controller", "pd", "--no-plots"});
  const SimResult pdg = sim({"--scenario", "paper-sim2", "--controller", "pd-gravity", "--no-plots"});
  ASSERT_EQ(pd.exit_code, 0) << pd.err;
  ASSERT_EQ(pdg.exit_code, 0) << pdg.err;
  EXPECT_EQ(pd.summary.at("controller"), "pd");
  const auto e_pd = numbers(pd.summary.at("steady_state_error"));
  const auto e_pdg = numbers(pdg.summary.at("steady_state_error"));
  ASSERT_EQ(e_pd.size(), 5U);
  // The lower boom carries the most weight: without compensation it sags by
  // gravity torque / kp; with compensation the error is within the encoder's reach.
  EXPECT_GT(std::fabs(e_pd[1]), 0.05 * kDeg);
  EXPECT_LT(std::fabs(e_pdg[1]), 0.5 * std::fabs(e_pd[1]));
}

TEST(SimScenario, TipOverApproachIsStoppedByTheEnvelopeBeforeTheTruckTips) {
  const SimResult r = sim({"--scenario", "tip-over-approach", "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.summary.at("tip_over"), false);
  EXPECT_EQ(r.summary.at("wheel_lifted"), false);
  EXPECT_GT(number(r.summary.at("ecu_counters"), "envelope_limited_ticks"), 0);
  // The operator asked for a pose whose margin (0.027 m) is under the limit
  // (0.10 m): the boom stops short of it and the margin stays near the limit.
  EXPECT_GT(number(r.summary, "min_cop_margin_m"), 0.05);
  const auto fq = numbers(r.summary.at("final_q"));
  ASSERT_EQ(fq.size(), 5U);
  EXPECT_LT(fq[3], 1.2 - 0.05);  // the extension did not reach full stroke
  // Neither the truck's whole wrench nor the boom's held one ever passed an edge.
  EXPECT_GT(number(r.summary, "min_force_angle_Nrad"), 0);
  EXPECT_GT(number(r.summary, "min_applied_force_angle_Nrad"), 0);
  EXPECT_EQ(number(r.summary, "applied_tip_over_periods"), 0);
}

// Plain PD cannot hold this load: the boom sinks over the side whatever the envelope
// allows, the right wheels lift and the truck pivots on its left edge.
TEST(SimScenario, TipOverApproachWithPlainPdTipsTheTruck) {
  const SimResult r = sim({"--scenario", "tip-over-approach", "--controller", "pd", "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.summary.at("tip_over"), true);
  EXPECT_EQ(r.summary.at("wheel_lifted"), true);
  // Pivoting, the ground carries the truck on the edge alone: the whole wrench's
  // force angle about that edge is 0 (no restoring moment left), never positive.
  EXPECT_LE(number(r.summary, "min_force_angle_Nrad"), 0);
  EXPECT_GT(number(r.summary, "applied_tip_over_periods"), 0);
}

TEST(SimScenario, SlewToSideMovesTheLoadToTheLeftWheels) {
  const SimResult r = sim({"--scenario", "slew-to-side", "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto loads = numbers(r.summary.at("final_wheel_loads"));  // fl, fr, rl, rr
  ASSERT_EQ(loads.size(), 4U);
  EXPECT_GT(loads[0], loads[1]);  // boom over the left side
  EXPECT_GT(loads[2], loads[3]);
  EXPECT_FALSE(std::isnan(number(r.summary, "settling_time_s")));
}

TEST(SimScenario, PlotsArePngFiles) {
  if (!boomrt::test::on_path("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
  const SimResult r = sim({"--scenario", "paper-sim1", "--duration", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* png : {"joint_angles.png", "joint_torques.png", "base_moments.png", "base_forces.png",
                          "wheel_loads.png", "stability.png"}) {
    const std::string head = read_file(r.dir + "/" + png).substr(0, 8);
    EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8)) << png;
    EXPECT_FALSE(exists(r.dir + "/" + png + ".tmp")) << png;
  }
}

// A scenario file with a sensor-silence fault: the ECU must hold within its
// configured time, never drive the boom on stale data, and come back when the
// sensors do (short silence) or latch FAULT (long silence).
std::string silence_scenario(double start_s, double end_s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "name = \"silence\"\nduration = 3.0\nstart = [0.3, 0.3, 0.0, 0.0, 0.0]\n"
                "[[setpoint]]\ntime = 0.2\nq = [0.6, 0.3, 0.0, 0.0, 0.0]\n"
                "[[fault]]\nkind = \"sensor-silence\"\nstart = %g\nend = %g\n",
                start_s, end_s);
  return buf;
}

TEST(SimFaults, ShortSensorSilenceHoldsThenRecovers) {
  const std::string file = write_temp("short.toml", silence_scenario(1.0, 1.05));
  const SimResult r = sim({"--scenario", file, "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(first_fault(r.summary).at("reaction"), "hold");
  const double detected = number(first_fault(r.summary), "detected_after_ms");
  ASSERT_FALSE(std::isnan(detected));
  EXPECT_LE(detected, 50);
  EXPECT_FALSE(std::isnan(number(first_fault(r.summary), "recovered_at_s")));
  EXPECT_EQ(number(first_fault(r.summary), "driven_while_not_running_periods"), 0);
}

TEST(SimFaults, LongSensorSilenceLatchesFaultAndTheBoomStops) {
  const std::string file = write_temp("long.toml", silence_scenario(1.0, 2.5));
  const SimResult r = sim({"--scenario", file, "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.summary.at("ecu_final_mode"), "fault");
  EXPECT_EQ(first_fault(r.summary).at("reaction"), "hold->fault");
  // HOLD lasts [control.fault] hold_max (0.5 s) before the latch.
  EXPECT_LE(number(first_fault(r.summary), "detected_after_ms"), 50);
  EXPECT_TRUE(std::isnan(number(first_fault(r.summary), "recovered_at_s")));  // latched: needs a reset
  EXPECT_EQ(number(first_fault(r.summary), "driven_while_not_running_periods"), 0);
}

// The machine file's fault times are seconds: at 100 Hz the ECU holds, recovers and
// latches after the same times as at 1 kHz (to within one 10 ms period), where tick
// counts would have made every reaction ten times slower (a 0.7 s silence would only
// have held: hold_max 500 ticks is 5 s at 100 Hz).
TEST(SimFaults, TheLoopRateChangesNoReactionTime) {
  const std::string short_file = write_temp("rate_short.toml", silence_scenario(1.0, 1.2));
  const std::string long_file = write_temp("rate_long.toml", silence_scenario(1.0, 1.7));
  for (const char* rate : {"1000", "100"}) {
    // Computed torque: the file's PD gains are tuned for 1 kHz.
    const std::vector<std::string> args = {"--no-plots", "--controller", "computed-torque", "--rate", rate};
    std::vector<std::string> short_args = args;
    short_args.insert(short_args.end(), {"--scenario", short_file});
    const SimResult s = sim(short_args);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    EXPECT_EQ(first_fault(s.summary).at("reaction"), "hold") << rate << " Hz";
    EXPECT_LE(number(first_fault(s.summary), "detected_after_ms"), 10.0) << rate << " Hz: stale_after is 10 ms";
    const double recovered = number(first_fault(s.summary), "recovered_at_s");
    EXPECT_GE(recovered, 1.2) << rate << " Hz";
    EXPECT_LE(recovered, 1.2 + 0.005 + 0.01 + 1e-9) << rate << " Hz: recover_valid_time 5 ms, one period";
    std::vector<std::string> long_args = args;
    long_args.insert(long_args.end(), {"--scenario", long_file});
    const SimResult l = sim(long_args);
    ASSERT_EQ(l.exit_code, 0) << l.err;
    EXPECT_EQ(first_fault(l.summary).at("reaction"), "hold->fault") << rate << " Hz: hold_max is 0.5 s";
    EXPECT_EQ(l.summary.at("ecu_final_mode"), "fault") << rate << " Hz";
  }
}

// A scenario's [sensors] reaches the simulated sensors: the summary states them, and
// the ECU's payload estimate follows what they measure. Without transducer noise an
// empty platform weighs 0; a bias on the lower boom's effort moves the estimate its
// way (2 kN m at this pose: about 27 kg).
std::string sensors_scenario(double payload_kg, double bias_Nm) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "name = \"sensors\"\nduration = 3.0\nstart = [0.0, 0.5, 0.3, 0.0, 0.0]\npayload = %g\n"
                "[sensors]\neffort_noise = [0.0, 0.0, 0.0, 0.0, 0.0]\neffort_bias = [0.0, %g, 0.0, 0.0, 0.0]\n"
                "seed = 7\n",
                payload_kg, bias_Nm);
  return buf;
}

TEST(SimScenarioFile, SensorsTableReachesTheSimulatedSensors) {
  const SimResult empty = sim({"--scenario", write_temp("sensors0.toml", sensors_scenario(0, 0)), "--no-plots"});
  ASSERT_EQ(empty.exit_code, 0) << empty.err;
  const std::vector<double> zeros(5, 0.0);
  EXPECT_EQ(numbers(empty.summary.at("effort_sensors").at("noise_std")), zeros) << empty.summary;
  EXPECT_EQ(numbers(empty.summary.at("effort_sensors").at("bias")), zeros) << empty.summary;
  EXPECT_NEAR(number(empty.summary, "payload_estimate_kg"), 0.0, 0.5);
  double estimate[3];
  const double bias[3] = {-2000, 0, 2000};
  for (int k = 0; k < 3; ++k) {
    const SimResult r = sim({"--scenario", write_temp("sensors_b.toml", sensors_scenario(159, bias[k])), "--no-plots"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.summary.at("payload_estimate_valid"), true) << bias[k];
    estimate[k] = number(r.summary, "payload_estimate_kg");
  }
  EXPECT_NEAR(estimate[1], 159.0, 3.0);
  EXPECT_GT(estimate[2] - estimate[1], 10.0) << "a positive effort bias weighs more";
  EXPECT_GT(estimate[1] - estimate[0], 10.0) << "a negative effort bias weighs less";
}

TEST(SimScenarioFile, BadSensorsAreRefusedWithTheKey) {
  const std::string base = "name = \"s\"\nduration = 1.0\nstart = [0.0, 0.5, 0.3, 0.0, 0.0]\n[sensors]\n";
  const struct {
    const char* line;
    const char* message;
  } cases[] = {
      {"effort_noise = [0.0, -1.0, 0.0, 0.0, 0.0]", "sensors.effort_noise[1]: must not be negative"},
      {"effort_bias = [0.0, 0.0]", "sensors.effort_bias: has 2 entries; the machine has 5 joints"},
      {"position_latency = 0.5", "sensors.position_latency: must be in [0, 0.064] s"},
      {"seed = -1", "sensors.seed: must be a non-negative integer"},
      {"effort_nois = [0.0, 0.0, 0.0, 0.0, 0.0]", "sensors.effort_nois: unknown key"},
  };
  for (const auto& c : cases) {
    const std::string file = write_temp("bad_sensors.toml", base + c.line + "\n");
    const SimResult r = sim({"--scenario", file, "--no-plots"});
    EXPECT_EQ(r.exit_code, 2) << c.line;
    EXPECT_NE(r.err.find(file + ":5: " + c.message), std::string::npos) << c.line << "\nstderr: " << r.err;
  }
}

TEST(SimScenarioFile, ErrorsNameTheFileTheLineAndTheKey) {
  struct Case {
    const char* text;
    const char* expect;  // regex on stderr
  } cases[] = {
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\nspeed = 3\n", ":3: speed: unknown key"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0]\n", ":2: start: has 4 entries; the machine has 5 joints"},
      {"start = [0, 0.3, 0, 0, 0]\n", ": duration: missing key"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[fault]]\nkind = \"gremlins\"\nstart = 1.0\nend = 2.0\n",
       ":4: fault\\[0\\].kind: unknown fault 'gremlins'"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\nq = [0, 0.3, 0, 0, \"x\"]\n",
       ":5: setpoint\\[0\\].q\\[4\\]: must be a finite number"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\ncontroller = \"bang-bang\"\n", ":3: controller: must be"},
      // Tip set points: exactly one of q, tip and rebalance; tip is 3 finite numbers in range.
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\nq = [0, 0.3, 0, 0, 0]\ntip = [1, 2, 3]\n",
       ":6: setpoint\\[0\\]\\.tip: give one of q, tip and rebalance = true, not several"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\ntip = [1, 2, 3]\nrebalance = true\n",
       ":6: setpoint\\[0\\]\\.rebalance: give one of q, tip and rebalance = true, not several"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\nmove_time = 2.0\n",
       ":3: setpoint\\[0\\]\\.q: missing key \\(a set point has one of q, tip and rebalance = true\\)"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\ntip = [1, 2]\n",
       ":5: setpoint\\[0\\]\\.tip: expected 3 numbers, got 2"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\ntip = [1, nan, 3]\n",
       ":5: setpoint\\[0\\]\\.tip\\[1\\]: value is not finite"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\ntip = [1, 100, 3]\n",
       ":5: setpoint\\[0\\]\\.tip\\[1\\]: must be within \\+-83.886 m"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\ntip = [1, 2, 3]\nmode = \"fastest\"\n",
       ":6: setpoint\\[0\\]\\.mode: must be \"stable\" or \"nearest\""},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\nrebalance = true\nmode = \"nearest\"\n",
       ":6: setpoint\\[0\\]\\.mode: goes with tip only"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\nrebalance = false\n",
       ":5: setpoint\\[0\\]\\.rebalance: must be true"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\nrebalance = true\nmove_time = 70.0\n",
       ":6: setpoint\\[0\\]\\.move_time: must be <= 65.535 s"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0]\n[[setpoint]]\ntime = 1.0\ntip = [1, 2, 3]\nspeed = 3\n",
       ":6: setpoint\\[0\\]\\.speed: unknown key"},
      {"duration = 2.0\nstart = [0, 0.3, 0, 0, 0\n", "TOML syntax error"},
  };
  for (const Case& c : cases) {
    const std::string file = write_temp("bad.toml", c.text);
    const auto res = run_cli({"sim", "--no-plots", "--out", unique_temp("bad"), "--scenario", file});
    EXPECT_EQ(res.exit_code, 2) << c.text;
    EXPECT_TRUE(std::regex_search(res.err, std::regex(c.expect))) << c.text << "\nstderr: " << res.err;
  }
}

TEST(SimScenarioFile, PosesOutsideTheJointLimitsAreRefused) {
  const std::string file = write_temp("limits.toml", "duration = 2.0\nstart = [0, 2.0, 0, 0, 0]\n");
  const auto res = run_cli({"sim", "--no-plots", "--out", unique_temp("lim"), "--scenario", file});
  EXPECT_EQ(res.exit_code, 2);
  EXPECT_NE(res.err.find("start"), std::string::npos) << res.err;
  EXPECT_NE(res.err.find("outside the joint's limits"), std::string::npos) << res.err;
}

TEST(SimArguments, BadArgumentsExitTwoWithTheOptionNamed) {
  const std::pair<const char*, const char*> bad[] = {{"--scenario", "nowhere"}, {"--controller", "bang"},
                                                     {"--rate", "0"},          {"--duration", "-1"},
                                                     {"--integrator", "euler"}, {"--bogus", "1"}};
  for (const auto& [option, value] : bad) {
    const auto res = run_cli({"sim", "--no-plots", "--out", unique_temp("args"), option, value});
    EXPECT_EQ(res.exit_code, 2) << option << " " << value;
    EXPECT_FALSE(res.err.empty()) << option << " " << value;
  }
}

}  // namespace
