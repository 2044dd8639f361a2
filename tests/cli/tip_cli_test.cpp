// `boomrt tip` and `boomrt envelope --morph` as a user runs them: the chosen and the
// naive shape put the tip on the target, their scores are what `boomrt loads` says of
// the same joints, a target no shape reaches exits 2 with the reason, and the
// envelope with morphing carries one morphed entry per angle.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "json_read.hpp"
#include "run_cli.hpp"

namespace boomrt::test {
namespace {

const std::string kConfig = std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml";

std::string joined(const std::vector<double>& v) {
  std::string s;
  char buf[40];
  for (const double x : v) {
    std::snprintf(buf, sizeof buf, "%.17g", x);
    s += (s.empty() ? "" : ",") + std::string(buf);
  }
  return s;
}

// `boomrt loads --q Q --json`'s stability for the same machine, payload and slope.
Json loads_stability(const std::vector<double>& q, const std::string& payload, const std::string& roll) {
  const CliResult r =
      run_cli({"loads", "--config", kConfig, "--q", joined(q), "--payload", payload, "--slope-roll", roll, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return parse_json(r.out).at("stability");
}

TEST(TipCli, BothShapesReachTheTargetAndScoreAsBoomrtLoadsScoresThem) {
  const std::vector<double> target = {-1.2, 6.0, 5.0};
  for (const char* roll : {"0", "0.0872665"}) {
    const CliResult r = run_cli({"tip", "--config", kConfig, "--tip", joined(target), "--payload", "238.5",
                                 "--slope-roll", roll, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Json j = parse_json(r.out);
    for (const Json* shape : {&j, &j.at("naive")}) {
      const std::vector<double> q = numbers(shape->at("q"));
      const std::vector<double> tip = numbers(shape->at("tip"));
      ASSERT_EQ(q.size(), 5u);
      ASSERT_EQ(tip.size(), 3u);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(tip[static_cast<std::size_t>(i)], target[static_cast<std::size_t>(i)], 1e-9);
      const Json s = loads_stability(q, "238.5", roll);
      EXPECT_NEAR(number_or_nan(shape->at("min_load_ratio")), number_or_nan(s.at("min_load_ratio")), 1e-9);
      EXPECT_NEAR(number_or_nan(shape->at("cop_margin_m")), number_or_nan(s.at("cop_margin_m")), 1e-9);
      EXPECT_GE(number_or_nan(shape->at("lowest_point_m")), 0.3);
    }
    EXPECT_TRUE(j.at("meets_warning").get<bool>());
    EXPECT_GE(number_or_nan(j.at("cop_margin_m")), number_or_nan(j.at("warning_margin_m")));
    EXPECT_GE(number_or_nan(j.at("min_load_ratio")), number_or_nan(j.at("naive").at("min_load_ratio")));
    EXPECT_EQ(j.at("candidates").get<int>(), 204);
  }
}

TEST(TipCli, TargetsNoShapeReachesExitTwoWithTheReason) {
  const std::pair<std::string, std::string> cases[] = {
      {"-1.2,30,5", "out of reach"},
      {"2,5,-0.9", "below the ground plane"},
      {"-0.2,0,7.6", "reachable only outside the joint limits"},
  };
  for (const auto& [tip, reason] : cases) {
    const CliResult r = run_cli({"tip", "--config", kConfig, "--tip", tip});
    EXPECT_EQ(r.exit_code, 2) << tip;
    EXPECT_NE(r.err.find(reason), std::string::npos) << tip << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"tip", "--config", kConfig}, {"tip", "--config", kConfig, "--tip", "1,2"},
        {"tip", "--config", kConfig, "--tip", "1,2,3", "--grid"}, {"tip", "--config", kConfig, "--tip", "1,2,3", "--plot", "x.png"},
        {"tip", "--config", kConfig, "--tip", "1,2,1e9"}, {"tip", "--config", kConfig, "--tip", "1,2,3", "--clearance", "-1"}}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(TipCli, GridCountsTheReachableTargetsAndGainsNothingNegativeInTheLoadRatio) {
  const CliResult r = run_cli({"tip", "--config", kConfig, "--grid", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = parse_json(r.out);
  EXPECT_EQ(j.at("targets").get<int>(), 3264);
  EXPECT_GE(j.at("reachable").get<int>(), 300);
  // The naive shape is one of the candidates the choice is made from, and at rated load on
  // level ground every shape of the grid is above the warning level.
  EXPECT_GE(number_or_nan(j.at("min_load_ratio_gain").at("worst")), 0.0);
  EXPECT_GT(number_or_nan(j.at("min_load_ratio_gain").at("median")), 0.0);
}

TEST(EnvelopeCli, MorphingAddsOneMorphedEntryPerAngle) {
  const CliResult r = run_cli({"envelope", "--config", kConfig, "--q", "0,0.5,0.3,0.2,-0.8", "--step-deg", "30",
                               "--morph", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = parse_json(r.out);
  const std::size_t n = numbers(j.at("angles_deg")).size();
  EXPECT_EQ(n, 13u);
  EXPECT_EQ(numbers(j.at("morph_min_load_ratio")).size(), n);
  EXPECT_EQ(numbers(j.at("morph_cop_margin_m")).size(), n);
  const std::vector<double> morphed = numbers(j.at("morphed"));
  ASSERT_EQ(morphed.size(), n);
  for (double f : morphed) EXPECT_EQ(f, 1.0);
}

}  // namespace
}  // namespace boomrt::test
