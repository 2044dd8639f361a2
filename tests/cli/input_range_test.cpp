// The tools' inputs at their edge: numbers refuse what is not a plain decimal, and inputs beyond the range the models compute
// (1e308, angles past the sin/cos kernel's exact range, overflowing payloads and
// slopes) exit 2 naming the input, never printing null, NaN or a tip-over.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <utility>

#include "run_cli.hpp"

namespace boomrt::test {
namespace {

const std::string kConfig = std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml";

// Exit 2, `message` on stderr (one line), nothing on stdout.
void expect_refused(const std::string& args, const std::string& message) {
  const CliResult r = run_cli_line(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\nstdout: " << r.out;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\nstderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << args << "\nstdout: " << r.out;
  EXPECT_EQ(r.err.find("null"), std::string::npos) << r.err;
}

TEST(InputRange, HugeJointValuesAreRefusedEvenWhenOutOfLimitsIsAllowed) {
  const std::string dyn = "dynamics --config '" + kConfig + "' --allow-out-of-limits --json ";
  const std::pair<std::string, std::string> cases[] = {
      {dyn + "--q 1e308,0,0,0,0", "--q entry 1 = 1e+308 is outside [-10000, 10000]"},
      // Past the sin/cos kernel's exact range (1e5 rad), still far below overflow.
      {dyn + "--q 0,2e5,0,0,0", "--q entry 2 = 200000 is outside"},
      {dyn + "--q 0,0,0,0,0 --qd 0,0,1e200,0,0", "--qd entry 3"},
      {dyn + "--q 0,0,0,0,0 --qdd 0,0,0,-1e300,0", "--qdd entry 4"},
      {"loads --config '" + kConfig + "' --allow-out-of-limits --q 1e308,0,0,0,0", "--q entry 1"},
  };
  for (const auto& [args, message] : cases) expect_refused(args, message);
}

TEST(InputRange, OverflowingPayloadsAndSlopesAreRefusedNotCalledATipOver) {
  const std::string loads = "loads --config '" + kConfig + "' --q 0,0.3,0,0.6,0 --json ";
  expect_refused(loads + "--payload 1e308", "--payload: '1e308' is not a mass in kg in [0, 1e5]");
  expect_refused(loads + "--slope-roll 1e308", "--slope-roll: '1e308' is not a slope in [-pi/2, pi/2] rad");
  expect_refused(loads + "--slope-pitch=-1e300", "--slope-pitch: '-1e300'");
  expect_refused("envelope --config '" + kConfig + "' --json --payload 1e308", "--payload");
  const std::string scenario = write_temp("huge_payload.toml", "duration = 1.0\nstart = [0, 0.3, 0, 0, 0]\npayload = 1e308\n");
  expect_refused("sim --json --no-plots --out '" + unique_temp("huge") + "' --scenario '" + scenario + "'",
                 "payload = 1e+308 kg is above");
}

TEST(InputRange, TheLargestAcceptedInputsGiveFiniteResults) {
  const CliResult r = run_cli_line("loads --config '" + kConfig + "' --q 0,0.3,0,0.6,0 --payload 1e5 --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"tip_over\":true"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("null"), std::string::npos) << r.out;
  const CliResult d = run_cli_line("dynamics --config '" + kConfig +
                              "' --allow-out-of-limits --q 1e4,1e4,1e4,1e4,1e4 --qd 1e3,1e3,1e3,1e3,1e3 "
                              "--qdd 1e5,1e5,1e5,1e5,1e5 --json");
  EXPECT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(d.out.find("null"), std::string::npos) << d.out;
}

TEST(InputRange, NumbersAreDecimalOnly) {
  const std::string dyn = "dynamics --config '" + kConfig + "' --q ";
  const std::pair<std::string, std::string> cases[] = {
      {dyn + "0x10,0,0,0,0", "--q: '0x10' is not a finite number (entry 1)"},
      {dyn + "' 0.1,0,0,0,0'", "--q: ' 0.1' is not a finite number (entry 1)"},
      {dyn + "'0.1 ,0,0,0,0'", "--q: '0.1 ' is not a finite number (entry 1)"},
      {dyn + "0,inf,0,0,0", "--q: 'inf' is not a finite number (entry 2)"},
      {dyn + "0,0,0,0,1e400", "--q: '1e400' is not a finite number (entry 5)"},
      {dyn + "0,0,0,0,0,", "--q: '' is not a finite number (entry 6)"},
      {"loads --config '" + kConfig + "' --q 0,0.3,0,0.6,0 --payload 0x10", "--payload: '0x10'"},
      {"envelope --config '" + kConfig + "' --step-deg ' 5'", "--step-deg: ' 5'"},
  };
  for (const auto& [args, message] : cases) expect_refused(args, message);
}

TEST(InputRange, BothSpellingsOfNegativeValuesWork) {
  for (const char* q : {"--q -0.2,0.2,0,0,0", "--q=-0.2,0.2,0,0,0"}) {
    const CliResult r = run_cli_line("loads --config '" + kConfig + "' " + q + " --slope-roll -0.05 --slope-pitch=-0.02 --json");
    EXPECT_EQ(r.exit_code, 0) << q << ": " << r.err;
    EXPECT_NE(r.out.find("\"slope_roll_rad\":-0.05"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace boomrt::test
