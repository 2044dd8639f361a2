// The chassis tilt sensor closed loop in boomrt sim: the plant's true attitude
// (slope + the sprung body's lean) goes out as SSI2 through the simulated sensor
// (noise, latency, J1939's z-down pitch), the ECU's estimate comes back in the
// summary and run.csv, and the tilt faults the runner injects hold the boom.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json_read.hpp"
#include "run_cli.hpp"

namespace {

using boomrt::test::parse_json;
using boomrt::test::read_file;
using boomrt::test::run_cli;
using boomrt::test::unique_temp;
using boomrt::test::write_temp;
using json = boomrt::test::Json;

constexpr double kNoiseStd = 0.01 * M_PI / 180.0;  // the simulated sensor's, per axis

// A scenario on a slope (ISO 8855: roll left side up, pitch nose down): the boom
// slews over the left side and holds; optional [[fault]] lines.
std::string slope_scenario(double roll, double pitch, const std::string& faults = "", double duration_s = 6.0) {
  std::ostringstream s;
  s.precision(17);
  s << "duration = " << duration_s << "\nstart = [0.0, 0.26, 0.0, 0.0, 0.0]\nslope_roll = " << roll << "\nslope_pitch = " << pitch
    << "\n\n[[setpoint]]\ntime = 0.3\nq = [1.2, 0.4, 0.2, 0.3, 0.0]\n" << faults;
  return s.str();
}

struct SimOutcome {
  json summary;
  std::string dir;
};

SimOutcome run(const std::string& scenario_text, const std::vector<std::string>& extra = {}) {
  SimOutcome r;
  const std::string file = write_temp("tilt.toml", scenario_text);
  r.dir = unique_temp("tilt_out");
  std::vector<std::string> args = {"sim", "--scenario", file, "--out", r.dir, "--no-plots", "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto res = run_cli(args);
  EXPECT_EQ(res.exit_code, 0) << res.err;
  r.summary = parse_json(res.out);
  return r;
}

// The config/f450_boom.toml with its tilt sensor taken away (level ground assumed).
std::string machine_without_tilt_sensor() {
  std::string text = read_file(std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml");
  const std::string key = "present = true";
  const std::size_t at = text.find(key, text.find("[sensors.tilt]"));
  EXPECT_NE(at, std::string::npos);
  text.replace(at, key.size(), "present = false");
  return write_temp("no_tilt.toml", text);
}

class SlopeSigns : public ::testing::TestWithParam<std::pair<double, double>> {};

// Plant truth -> SSI2 -> the ECU's estimate: equal to the sensor's noise, with the
// signs of the slope (the lean the boom adds is smaller than these slopes).
TEST_P(SlopeSigns, TheEcusAttitudeIsThePlantsTrueOneToTheSensorsNoise) {
  const auto [roll, pitch] = GetParam();
  const SimOutcome r = run(slope_scenario(roll, pitch));
  const json& truth = r.summary["attitude_true_rad"];
  const json& est = r.summary["attitude_estimate_rad"];
  ASSERT_TRUE(est.is_object()) << r.summary.dump();
  EXPECT_TRUE(est["valid"].get<bool>());
  EXPECT_NEAR(est["roll"].get<double>(), truth["roll"].get<double>(), 5 * kNoiseStd);
  EXPECT_NEAR(est["pitch"].get<double>(), truth["pitch"].get<double>(), 5 * kNoiseStd);
  EXPECT_EQ(std::signbit(truth["roll"].get<double>()), std::signbit(roll));
  EXPECT_EQ(std::signbit(truth["pitch"].get<double>()), std::signbit(pitch));
  EXPECT_EQ(std::signbit(est["roll"].get<double>()), std::signbit(roll));
  EXPECT_EQ(std::signbit(est["pitch"].get<double>()), std::signbit(pitch));
  EXPECT_NEAR(truth["roll"].get<double>(), roll, 0.06) << "slope + lean";
  EXPECT_NEAR(truth["pitch"].get<double>(), pitch, 0.02);
  EXPECT_EQ(r.summary["ecu_final_mode"], "run");
  const json& c = r.summary["ecu_counters"];
  EXPECT_EQ(c["tilt_frames"].get<double>(), r.summary["tilt_sensor"]["frames_sent"].get<double>());
  EXPECT_EQ(c["tilt_frames_accepted"].get<double>(), c["tilt_frames"].get<double>());
  EXPECT_EQ(c["attitude_invalid_ticks"].get<double>(), 0);
  EXPECT_EQ(c["holds"].get<double>(), 0);

  // run.csv: every row's estimate within the noise and one sensor period of the truth.
  std::istringstream csv(read_file(r.dir + "/run.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "run.csv has no " << name;
    return 0;
  };
  const int rt = col("roll_true_rad"), pt = col("pitch_true_rad"), re = col("roll_est_rad"), pe = col("pitch_est_rad");
  double worst = 0;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    for (std::istringstream l(line); std::getline(l, line, ',');) v.push_back(std::strtod(line.c_str(), nullptr));
    if (++rows < 100) continue;  // the first frames (the ride model settling under the boom)
    worst = std::fmax(worst, std::fmax(std::fabs(v[static_cast<std::size_t>(re)] - v[static_cast<std::size_t>(rt)]),
                                       std::fabs(v[static_cast<std::size_t>(pe)] - v[static_cast<std::size_t>(pt)])));
  }
  EXPECT_EQ(rows, 6001);
  // 5 sigma of noise, plus what the lean changes in two sensor periods (latency and
  // the sample held between frames) while the boom slews.
  EXPECT_LT(worst, 5 * kNoiseStd + 2e-3);
}

INSTANTIATE_TEST_SUITE_P(SimTilt, SlopeSigns,
                         ::testing::Values(std::make_pair(0.0872664626, -0.05), std::make_pair(-0.06, 0.08)),
                         [](const ::testing::TestParamInfo<std::pair<double, double>>& p) {
                           return std::string(p.param.first > 0 ? "RollLeftUpNoseUp" : "RollRightUpNoseDown");
                         });

// The same move on a 5 deg roll: gravity compensated along the measured attitude
// settles; assuming level ground (present = false) leaves the error it always did.
TEST(SimTilt, OnASlopeTheBoomSettlesOnlyWithTheTiltSensor) {
  const std::string scenario = slope_scenario(0.0872664626, 0.0, "", 10.0);  // settles in about 6 s
  const SimOutcome with = run(scenario);
  const SimOutcome without = run(scenario, {"--config", machine_without_tilt_sensor()});
  ASSERT_TRUE(with.summary["settling_time_s"].is_number()) << with.summary.dump();
  EXPECT_TRUE(without.summary["settling_time_s"].is_null());
  EXPECT_TRUE(without.summary["attitude_estimate_rad"].is_null());
  EXPECT_FALSE(without.summary["tilt_sensor"]["present"].get<bool>());
  EXPECT_EQ(without.summary["tilt_sensor"]["frames_sent"].get<double>(), 0) << "no sensor on that truck";
  double e_with = 0, e_without = 0;
  for (int i = 0; i < 5; ++i) {
    e_with = std::fmax(e_with, std::fabs(with.summary["steady_state_error"][i].get<double>()));
    e_without = std::fmax(e_without, std::fabs(without.summary["steady_state_error"][i].get<double>()));
  }
  EXPECT_LT(e_with, 0.1 * M_PI / 180);
  EXPECT_GT(e_without, 0.3 * M_PI / 180);
}

struct TiltCase {
  const char* kind;
  const char* extra;  // more [[fault]] keys
  double hold_within_s;  // after the fault starts
  bool recovers;
};

class SimTiltFault : public ::testing::TestWithParam<TiltCase> {};

// Each tilt fault from 1.0 to 1.3 s: HOLD with cause 10 within the machine file's
// reaction time ([sensors.tilt] timeout + hold_after for silence, hold_after and a
// frame period for the others), the boom held, and RUN again once the frames are good.
TEST_P(SimTiltFault, HoldsOnTimeWithTheAttitudeCauseAndRunsAgain) {
  const TiltCase& tc = GetParam();
  const SimOutcome r = run(slope_scenario(0.05, -0.03, std::string("\n[[fault]]\nkind = \"") + tc.kind +
                                                     "\"\nstart = 1.0\nend = 1.3\n" + tc.extra));
  const json& s = r.summary;
  double hold_t = -1, run_t = -1;
  for (const json& e : s["ecu_counters"]["transitions"]) {
    if (e["to"] == "HOLD" && hold_t < 0) {
      hold_t = e["t_s"].get<double>();
      EXPECT_EQ(e["cause"].get<double>(), 10) << "kAttitudeInvalid";
    }
    if (e["to"] == "RUN" && hold_t >= 0 && run_t < 0) run_t = e["t_s"].get<double>();
    EXPECT_NE(e["to"], "FAULT");
  }
  ASSERT_GE(hold_t, 1.0) << s["ecu_counters"].dump();
  EXPECT_LE(hold_t - 1.0, tc.hold_within_s);
  EXPECT_EQ(s["faults"][0]["reaction"], "hold");
  EXPECT_EQ(s["faults"][0]["driven_while_not_running_periods"].get<double>(), 0);
  if (tc.recovers) {
    ASSERT_GE(run_t, 1.3 - 1e-9);
    EXPECT_LE(run_t, 1.3 + 0.05);
  }
  EXPECT_EQ(s["ecu_final_mode"], "run");
  EXPECT_EQ(s["ecu_counters"]["attitude_holds"].get<double>(), 1);
}

INSTANTIATE_TEST_SUITE_P(
    SimTilt, SimTiltFault,
    ::testing::Values(TiltCase{"tilt-silence", "", 0.05 + 0.03 + 0.001, true},
                      TiltCase{"tilt-not-functional", "", 0.03 + 0.01 + 0.001, true},
                      // 0.2 rad: more than 20 deg/s can cover in the 0.3 s window.
                      TiltCase{"tilt-jump", "magnitude = 0.2\n", 0.03 + 0.01 + 0.001, true}),
    [](const ::testing::TestParamInfo<TiltCase>& p) {
      std::string n = p.param.kind;
      for (char& ch : n) ch = ch == '-' ? '_' : ch;
      return n;
    });

}  // namespace
