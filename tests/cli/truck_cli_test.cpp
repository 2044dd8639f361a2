// `boomrt loads` and `boomrt envelope` as a user runs them: the JSON's balance
// identities, symmetry, the boom swinging load from side to side, lift-off and
// tip-over, the envelope sweep and its plot, and bad arguments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "json_read.hpp"
#include "run_cli.hpp"

namespace boomrt::test {
namespace {

const std::string kConfig = std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml";
// Sprung 5000 kg + unsprung 2 x 175 + 2 x 275 kg of the default truck.
const double kTruckWeight_N = 5900.0 * 9.80665;

struct Loads {
  double fl, fr, rl, rr, fz, mx, my;
  Json json;
};

// `boomrt loads --config <default machine> ARGS --json`, parsed.
Loads loads(std::vector<std::string> args) {
  args.insert(args.begin(), {"loads", "--config", kConfig});
  args.push_back("--json");
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  Loads l{};
  l.json = parse_json(r.out);
  const Json& w = l.json.at("wheel_loads");
  l.fl = number_or_nan(w.at("fl"));
  l.fr = number_or_nan(w.at("fr"));
  l.rl = number_or_nan(w.at("rl"));
  l.rr = number_or_nan(w.at("rr"));
  const std::vector<double> f = numbers(l.json.at("cg_wrench").at("force"));
  const std::vector<double> m = numbers(l.json.at("cg_wrench").at("moment"));
  EXPECT_EQ(f.size(), 3u);
  EXPECT_EQ(m.size(), 3u);
  if (f.size() == 3 && m.size() == 3) {
    l.fz = f[2];
    l.mx = m[0];
    l.my = m[1];
  }
  return l;
}

// --payload KG, at the precision the bisection needs.
std::vector<std::string> with_payload(std::vector<std::string> args, double kg) {
  char value[64];
  std::snprintf(value, sizeof value, "%.9f", kg);
  args.insert(args.end(), {"--payload", value});
  return args;
}

TEST(LoadsCli, JsonCarriesEveryKeyAndTheLoadsBalanceTheWeight) {
  const Loads l = loads({"--q", "0.7,0.5,0.3,0.6,-0.2"});
  for (const char* key : {"wheel_loads", "lifted", "cg_wrench", "stability"}) {
    EXPECT_TRUE(l.json.contains(key)) << key;
  }
  for (const char* key : {"min_load_ratio", "cop_margin_m", "force_angle", "critical_edge", "tip_over"}) {
    EXPECT_TRUE(l.json.at("stability").contains(key)) << key;
  }
  // Level ground: the loads carry the truck's weight plus the boom's downward force.
  const double sum = l.fl + l.fr + l.rl + l.rr;
  EXPECT_NEAR(sum, kTruckWeight_N - l.fz, 1e-9 * sum);
  EXPECT_EQ(l.json.at("stability").at("tip_over"), false);
}

TEST(LoadsCli, BoomForwardGivesSymmetricLoads) {
  const Loads l = loads({"--q", "0,0.5,0.3,0.6,-0.2"});
  EXPECT_NEAR(l.fl, l.fr, 1e-9 * l.fl);
  EXPECT_NEAR(l.rl, l.rr, 1e-9 * l.rl);
}

TEST(LoadsCli, SwingingTheBoomToTheLeftMovesLoadFromTheRightWheels) {
  const Loads fwd = loads({"--q", "0,0.3,0,1.2,0"});
  const Loads left = loads({"--q", "1.5707963267948966,0.3,0,1.2,0"});
  EXPECT_GT(left.fl, fwd.fl);
  EXPECT_GT(left.rl, fwd.rl);
  EXPECT_LT(left.fr, fwd.fr);
  EXPECT_LT(left.rr, fwd.rr);
  // The boom's rolling moment is positive (left side down) to the left.
  EXPECT_LT(left.mx, 0.0);
}

TEST(LoadsCli, HeavyPayloadLiftsAWheelAndAHeavierOneTipsTheTruck) {
  const std::vector<std::string> pose = {"--q", "1.5707963267948966,0,0,1.2,0"};
  const Loads rated = loads(pose);
  EXPECT_EQ(rated.json.at("status"), "ok");
  // Find where a wheel starts to lift (or the truck tips): bisection on the payload.
  auto beyond = [](const Loads& l) {
    const Json& lifted = l.json.at("lifted");
    return lifted.at("fl") != false || lifted.at("fr") != false || lifted.at("rl") != false || lifted.at("rr") != false ||
           l.json.at("status") == "tip_over";
  };
  double lo = 159, hi = 20000;
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (lo + hi);
    (beyond(loads(with_payload(pose, mid))) ? hi : lo) = mid;
  }
  RecordProperty("lift_off_payload_kg", std::to_string(hi));
  EXPECT_GT(hi, 159.0);
  EXPECT_LT(hi, 20000.0);
  // Just past lift-off the truck still stands, on three wheels, and says which one lifted.
  const Loads lifted = loads(with_payload(pose, hi));
  EXPECT_EQ(lifted.json.at("status"), "ok") << lifted.json;
  EXPECT_EQ(lifted.json.at("contacts"), 3) << lifted.json;
  const Json& wheels = lifted.json.at("lifted");
  EXPECT_TRUE(wheels.at("fl") == true || wheels.at("fr") == true || wheels.at("rl") == true || wheels.at("rr") == true)
      << lifted.json;
  EXPECT_GE(std::min({lifted.fl, lifted.fr, lifted.rl, lifted.rr}), 0.0);
  const Loads tipped = loads(with_payload(pose, 50000));
  EXPECT_EQ(tipped.json.at("status"), "tip_over");
  EXPECT_EQ(tipped.json.at("stability").at("tip_over"), true);
}

TEST(LoadsCli, SlopeChangesTheBalance) {
  const Loads level = loads({"--q", "0,0.3,0,0.6,0"});
  const Loads slope = loads({"--q", "0,0.3,0,0.6,0", "--slope-roll", "0.0872664626"});
  EXPECT_NE(level.fl - level.fr, slope.fl - slope.fr);
  // Rolled left side up: the right wheels carry more.
  EXPECT_GT(slope.fr, slope.fl);
}

TEST(LoadsCli, TableOutput) {
  const CliResult r = run_cli({"loads", "--config", kConfig, "--q", "0,0.3,0,0.6,0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* word : {"front left", "rear right", "min load ratio", "centre of pressure", "force angle"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

TEST(LoadsCli, BadArgumentsExitTwo) {
  const std::vector<std::vector<std::string>> bad = {{"--q", "0,0.3,0,0.6,0", "--payload", "-5"},
                                                     {"--q", "0,0.3,0,0.6,0", "--slope-roll", "abc"},
                                                     {"--q", "0,0.3,0"},
                                                     {"--q", "0,3.0,0,0.6,0"}};
  for (std::vector<std::string> args : bad) {
    args.insert(args.begin(), {"loads", "--config", kConfig});
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << command_line(args) << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << command_line(args);
  }
}

TEST(EnvelopeCli, SweepsAFullTurnSymmetrically) {
  const CliResult r = run_cli({"envelope", "--config", kConfig, "--step-deg", "5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = parse_json(r.out);
  const std::vector<double> angles = numbers(j.at("angles_deg"));
  const std::vector<double> margin = numbers(j.at("cop_margin_m"));
  const std::vector<double> beta = numbers(j.at("force_angle"));
  ASSERT_EQ(angles.size(), 73u);
  ASSERT_EQ(margin.size(), 73u);
  ASSERT_EQ(beta.size(), 73u);
  EXPECT_EQ(angles.front(), 0.0);
  EXPECT_EQ(angles.back(), 360.0);
  for (std::size_t k = 0; k < angles.size(); ++k) {
    EXPECT_NEAR(margin[k], margin[72 - k], 1e-9) << angles[k];  // the truck is symmetric left/right
  }
  // Over the side is less stable than over the cab.
  EXPECT_LT(beta[18], beta[0]);
  EXPECT_LE(j.at("worst_force_angle").get<double>(), beta[18]);
}

TEST(EnvelopeCli, PlotsAPng) {
  if (!on_path("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  const std::string png = unique_temp("envelope_test.png");
  std::remove(png.c_str());
  const CliResult r = run_cli({"envelope", "--config", kConfig, "--step-deg", "10", "--plot", png});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bytes = read_file(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_TRUE(read_file(png + ".tmp").empty()) << "the temporary file was renamed away";
}

TEST(EnvelopeCli, BadStepIsRefused) {
  const CliResult r = run_cli({"envelope", "--config", kConfig, "--step-deg", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--step-deg must be between 0.1 and 90"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace boomrt::test
