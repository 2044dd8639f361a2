// Bucket-tip set points closed loop in boomrt sim: the built-in tip scenarios run
// through the tool; the operator's TipSetPoint reaches the ECU over the bus, its
// TipStatus comes back, and run.csv's own columns (the tip the plant's joints reach,
// the wheel loads) show where the tip went and how the truck stands.
//
// The bounds are what the closed loop gives plus margin (measured on this build,
// x86-64 release): the reach scenarios with the machine file's PD+gravity law, the
// rebalance with computed torque (under PD+gravity the static sag differs along the
// family, and the tip with it, by up to 10 mm):
//   tip error at the end: stable 2.5 mm, nearest 7.9 mm, rebalance's nearest move
//   1.0 mm, the rebalanced tip 2.2 mm from where it was held;
//   rebalance: the tip's largest deviation from the request to the end 3.7 mm, within
//   the 5 mm it is to be held to (the reference holds it within 2 mm along its chords);
//   the truck's min wheel-load ratio over the last second: stable 0.679, nearest 0.629;
//   rebalance 0.650 -> 0.667 over the second before and the last.
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json_read.hpp"
#include "run_cli.hpp"

namespace {

using boomrt::test::Json;
using boomrt::test::read_file;
using boomrt::test::read_json_file;
using boomrt::test::run_cli;
using boomrt::test::unique_temp;
using boomrt::test::write_temp;

constexpr double kTipErrorBound_m = 0.015;    // at the end of a move (worst seen 6.5 mm)
constexpr double kHoldDeviationBound_m = 0.005;  // rebalance, request to end (seen 3.7 mm)
const double kTarget_m[3] = {-1.2, 5.0, 7.0};  // the built-ins' target (scenario.cpp)

// run.csv as columns by name.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "run.csv has no " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const { return rows[row][static_cast<std::size_t>(col(name))]; }
  // The first row at or after t_s.
  std::size_t row_at(double t_s) const {
    std::size_t k = 0;
    while (k + 1 < rows.size() && at(k, "t_s") < t_s - 1e-9) ++k;
    return k;
  }
  // The mean of a column over [from_s, to_s].
  double mean(const std::string& name, double from_s, double to_s) const {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double t = at(k, "t_s");
      if (t >= from_s - 1e-9 && t <= to_s + 1e-9) {
        sum += at(k, name);
        ++n;
      }
    }
    return n > 0 ? sum / n : std::nan("");
  }
  double tip_distance(std::size_t row, const double* p) const {
    return std::hypot(at(row, "tip_x_m") - p[0], at(row, "tip_y_m") - p[1], at(row, "tip_z_m") - p[2]);
  }
  // The least-loaded wheel's load [N], averaged over [from_s, to_s].
  double lightest_wheel_N(double from_s, double to_s) const {
    double lightest = 1e300;
    for (const char* w : {"load_fl_N", "load_fr_N", "load_rl_N", "load_rr_N"}) {
      lightest = std::fmin(lightest, mean(w, from_s, to_s));
    }
    return lightest;
  }
};

Csv read_csv(const std::string& path) {
  Csv c;
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  for (std::istringstream h(line); std::getline(h, line, ',');) c.header.push_back(line);
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::istringstream l(line); std::getline(l, line, ',');) {
      v.push_back(line.empty() ? std::nan("") : std::strtod(line.c_str(), nullptr));
    }
    c.rows.push_back(v);
  }
  return c;
}

struct TipRun {
  int exit_code = -1;
  std::string err;
  Json summary;
  Csv csv;
};

// One run of a built-in scenario per test program (they take a few seconds each).
const TipRun& run(const std::string& scenario) {
  static std::map<std::string, TipRun> runs;
  auto it = runs.find(scenario);
  if (it != runs.end()) return it->second;
  TipRun r;
  const std::string dir = unique_temp(scenario);
  const auto res = run_cli({"sim", "--scenario", scenario, "--no-plots", "--out", dir});
  r.exit_code = res.exit_code;
  r.err = res.err;
  if (r.exit_code == 0) {
    r.summary = read_json_file(dir + "/summary.json");
    r.csv = read_csv(dir + "/run.csv");
  }
  return runs.emplace(scenario, std::move(r)).first->second;
}

double number(const Json& j, const char* key) { return j.at(key).get<double>(); }

const Json& request(const TipRun& r, std::size_t k) { return r.summary.at("tip").at("requests").at(k); }

TEST(SimTip, TheTipSetPointArrivesAndTheTipIsAtTheTarget) {
  for (const char* scenario : {"tip-reach-side", "tip-reach-side-nearest"}) {
    SCOPED_TRACE(scenario);
    const TipRun& r = run(scenario);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.summary.at("ecu_final_mode"), "run");
    ASSERT_EQ(r.summary.at("tip").at("requests").size(), 1U);
    const Json& q = request(r, 0);
    EXPECT_EQ(q.at("mode"), std::string(scenario) == "tip-reach-side" ? "stable" : "nearest");
    EXPECT_EQ(q.at("state"), "arrived");
    EXPECT_EQ(q.at("refusal"), "none");
    EXPECT_NE(q.at("path"), "none");
    EXPECT_GT(number(r.summary.at("tip"), "tip_set_points_sent"), 10);
    // run.csv: the TipStatus the operator last received says arrived, and the tip the
    // plant's joints reach is at the target.
    const std::size_t last = r.csv.rows.size() - 1;
    EXPECT_EQ(r.csv.at(last, "tip_state"), 4);
    EXPECT_EQ(r.csv.at(last, "tip_refusal"), 0);
    const double error = r.csv.tip_distance(last, kTarget_m);
    EXPECT_LT(error, kTipErrorBound_m);
    EXPECT_NEAR(number(q, "tip_error_m"), error, 1e-6);
    // Before the request the tip is far from the target (over the cab).
    EXPECT_GT(r.csv.tip_distance(0, kTarget_m), 4.0);
  }
}

TEST(SimTip, TheStableShapeStandsBetterThanTheNearest) {
  const TipRun& stable = run("tip-reach-side");
  const TipRun& nearest = run("tip-reach-side-nearest");
  ASSERT_EQ(stable.exit_code, 0) << stable.err;
  ASSERT_EQ(nearest.exit_code, 0) << nearest.err;
  // The ECU's own report: the chosen shape above the nearest one; in nearest mode they agree.
  EXPECT_GT(number(request(stable, 0), "min_load_ratio"), number(request(stable, 0), "naive_min_load_ratio") + 0.03);
  EXPECT_NEAR(number(request(nearest, 0), "min_load_ratio"), number(request(nearest, 0), "naive_min_load_ratio"),
              1e-9);
  // The plant: over the run's last second, the truck's min wheel-load ratio and its
  // least-loaded wheel (the sprung body still sways a little: averaged).
  const double end = stable.csv.at(stable.csv.rows.size() - 1, "t_s");
  const double ratio_stable = stable.csv.mean("min_load_ratio", end - 1, end);
  const double ratio_nearest = nearest.csv.mean("min_load_ratio", end - 1, end);
  EXPECT_GT(ratio_stable, ratio_nearest + 0.03) << ratio_stable << " vs " << ratio_nearest;
  EXPECT_GT(stable.csv.lightest_wheel_N(end - 1, end), nearest.csv.lightest_wheel_N(end - 1, end) + 300);
  EXPECT_NEAR(number(request(stable, 0), "end_min_load_ratio"), stable.csv.at(stable.csv.rows.size() - 1, "min_load_ratio"),
              1e-6);
}

TEST(SimTip, RebalanceHoldsTheTipWhileTheLoadRatioImproves) {
  const TipRun& r = run("rebalance");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.summary.at("tip").at("requests").size(), 2U);
  const Json& reach = request(r, 0);
  const Json& rebalance = request(r, 1);
  EXPECT_EQ(reach.at("mode"), "nearest");
  EXPECT_EQ(reach.at("state"), "arrived");
  EXPECT_LT(number(reach, "tip_error_m"), kTipErrorBound_m);
  EXPECT_EQ(rebalance.at("mode"), "rebalance");
  EXPECT_EQ(rebalance.at("state"), "arrived");
  EXPECT_EQ(rebalance.at("path"), "along-family");
  EXPECT_EQ(number(rebalance, "sequence"), number(reach, "sequence") + 1);
  EXPECT_GT(number(rebalance, "min_load_ratio"), number(rebalance, "naive_min_load_ratio"));

  // run.csv: from the row the rebalance went out to the end, the tip stays by where it was.
  const double t_request = number(rebalance, "time_s");
  const std::size_t from = r.csv.row_at(t_request);
  const double held[3] = {r.csv.at(from, "tip_x_m"), r.csv.at(from, "tip_y_m"), r.csv.at(from, "tip_z_m")};
  double deviation = 0;
  bool moved = false;
  for (std::size_t k = from; k < r.csv.rows.size(); ++k) {
    deviation = std::fmax(deviation, r.csv.tip_distance(k, held));
    moved = moved || r.csv.at(k, "tip_state") == 3;
  }
  EXPECT_TRUE(moved) << "TipStatus never said moving";
  EXPECT_LT(deviation, kHoldDeviationBound_m);
  EXPECT_NEAR(number(rebalance, "max_tip_deviation_m"), deviation, 1e-6);
  // The telescope moved (the family's free joint), so the tip held is not the boom held.
  EXPECT_GT(std::fabs(r.csv.at(r.csv.rows.size() - 1, "q_extension_m") - r.csv.at(from, "q_extension_m")), 0.05);
  // The truck stands better at the end than when the rebalance went out (each over a second).
  const double end = r.csv.at(r.csv.rows.size() - 1, "t_s");
  const double before = r.csv.mean("min_load_ratio", t_request - 1, t_request);
  const double after = r.csv.mean("min_load_ratio", end - 1, end);
  EXPECT_GT(after, before + 0.008) << before << " -> " << after;
  EXPECT_GT(r.csv.lightest_wheel_N(end - 1, end), r.csv.lightest_wheel_N(t_request - 1, t_request) + 100);
}

TEST(SimTip, AScenarioFileTakesTipAndRebalanceEntries) {
  const std::string file = write_temp(
      "tip.toml",
      "duration = 1.5\nstart = [0.0, 0.6, 0.5, 0.0, -1.1]\n"
      "[[setpoint]]\ntime = 0.2\ntip = [-1.2, 5.0, 7.0]\nmode = \"nearest\"\nmove_time = 6.0\n"
      "[[setpoint]]\ntime = 1.0\nrebalance = true\n");
  const std::string dir = unique_temp("tipfile");
  const auto res = run_cli({"sim", "--scenario", file, "--no-plots", "--out", dir});
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const Json s = read_json_file(dir + "/summary.json");
  ASSERT_EQ(s.at("tip").at("requests").size(), 2U);
  EXPECT_EQ(s.at("tip").at("requests").at(0).at("mode"), "nearest");
  EXPECT_EQ(s.at("tip").at("requests").at(1).at("mode"), "rebalance");
  EXPECT_EQ(s.at("tip").at("requests").at(1).at("sequence"), 2);
  EXPECT_TRUE(s.at("tip").at("requests").at(1).at("max_tip_deviation_m").is_number());
  EXPECT_TRUE(s.at("tip").at("requests").at(0).at("max_tip_deviation_m").is_null());
  // A scenario without tip entries has no "tip" object.
  const std::string plain = write_temp("plain.toml", "duration = 0.2\nstart = [0.0, 0.6, 0.5, 0.0, -1.1]\n");
  const std::string dir2 = unique_temp("plain");
  ASSERT_EQ(run_cli({"sim", "--scenario", plain, "--no-plots", "--out", dir2}).exit_code, 0);
  EXPECT_FALSE(read_json_file(dir2 + "/summary.json").contains("tip"));
}

}  // namespace
