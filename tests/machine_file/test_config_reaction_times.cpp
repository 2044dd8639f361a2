// [control.fault] and [control.estimator] times [s] reach the executive as ticks of its
// period (FaultConfig, EstimatorConfig), and
// bad values are refused with FILE:LINE: key. The machine file is the default one
// with a line edited, as a user would.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "boomrt/control/joint_estimator.hpp"
#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/machine_file/machine_config.hpp"

namespace {
using boomrt::config::ConfigError;
using boomrt::config::MachineConfig;

const std::string kDefault = std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml";
std::string default_text() {
  std::ifstream in(kDefault);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The default file with the line starting `key =` replaced by `line` ("" drops it).
std::string with_line(const std::string& key, const std::string& line) {
  std::string text = default_text();
  const std::size_t at = text.find("\n" + key + " =");
  EXPECT_NE(at, std::string::npos) << "config/f450_boom.toml no longer has '" << key << " ='";
  if (at != std::string::npos) text.replace(at + 1, text.find('\n', at + 1) - at - 1, line);
  return text;
}

int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// Writes `text` to a file of this process (ctest runs cases in parallel) and loads it.
struct Loaded {
  std::string path;
  bool ok = false;
  MachineConfig<5> cfg;
  ConfigError err;
};
Loaded load(const std::string& name, const std::string& text) {
  Loaded l;
  l.path = ::testing::TempDir() + "/boomrt_estimator_keys_" + std::to_string(::getpid()) + "_" + name + ".toml";
  std::ofstream(l.path) << text;
  l.ok = boomrt::config::load_machine<5>(l.path, l.cfg, l.err);
  std::remove(l.path.c_str());
  return l;
}

boomrt::ecu::ExecutiveConfig<double, 5> executive_of(const MachineConfig<5>& cfg, double dt_s = 0.001) {
  boomrt::Model<double, 5> model;
  ConfigError err;
  EXPECT_TRUE(boomrt::config::build_model_from(cfg, model, err)) << err.to_string();
  return boomrt::config::executive_config_from(cfg, model, dt_s);
}

TEST(ReactionTimeKeys, ReacquireAfterReachesTheExecutiveAsTicksOfItsPeriod) {
  const Loaded l = load("twelve", with_line("reacquire_after", "reacquire_after = 0.012"));
  ASSERT_TRUE(l.ok) << l.err.to_string();
  EXPECT_DOUBLE_EQ(l.cfg.control.reaction.estimator_reacquire_after_s, 0.012);
  const auto e = executive_of(l.cfg);
  EXPECT_EQ(e.estimator.reacquire_after_missed, 12U);
  EXPECT_EQ(e.estimator.max_consecutive_rejects, 50U);  // its neighbour keeps the file's value
  EXPECT_EQ(boomrt::control::validate(e.estimator), boomrt::control::EstimatorConfigError::kOk);
  // 12 ms at 100 Hz is 1.2 periods: two ticks, never fewer than the time asks for.
  EXPECT_EQ(executive_of(l.cfg, 0.01).estimator.reacquire_after_missed, 2U);
}

// Without a key the reaction is the core's default at 1 kHz: one source of defaults.
TEST(ReactionTimeKeys, AbsentKeysGiveTheCoreTickDefaultsAt1kHz) {
  std::string text = default_text();
  for (const char* key : {"lost_after", "reacquire_after", "startup_timeout", "init_valid_time", "stale_after",
                          "recover_valid_time", "hold_max", "overrun_window", "overrun_limit", "input_max_age"}) {
    const std::size_t at = text.find(std::string("\n") + key + " =");
    ASSERT_NE(at, std::string::npos) << key;
    text.erase(at + 1, text.find('\n', at + 1) - at);
  }
  const Loaded l = load("absent", text);
  ASSERT_TRUE(l.ok) << l.err.to_string();
  const auto e = executive_of(l.cfg);
  const boomrt::control::FaultConfig f{};
  const boomrt::control::EstimatorConfig<double, 5> est{};
  EXPECT_EQ(e.estimator.reacquire_after_missed, est.reacquire_after_missed);
  EXPECT_EQ(e.estimator.max_consecutive_rejects, est.max_consecutive_rejects);
  EXPECT_EQ(e.fault.startup_timeout_ticks, f.startup_timeout_ticks);
  EXPECT_EQ(e.fault.init_valid_ticks, f.init_valid_ticks);
  EXPECT_EQ(e.fault.stale_after_ticks, f.stale_after_ticks);
  EXPECT_EQ(e.fault.recover_valid_ticks, f.recover_valid_ticks);
  EXPECT_EQ(e.fault.hold_max_ticks, f.hold_max_ticks);
  EXPECT_EQ(e.fault.overrun_window_ticks, f.overrun_window_ticks);
  EXPECT_EQ(e.fault.overrun_limit, f.overrun_limit);
  EXPECT_EQ(e.fault.input_max_age_ticks, f.input_max_age_ticks);
}

// The point of seconds: at 100 Hz every reaction comes after the same time as at
// 1 kHz (ticks x period), to within the one period the rounding up may add.
TEST(ReactionTimeKeys, ReactionTimesKeepEveryReactionAtAnyRate) {
  const Loaded l = load("default", default_text());
  ASSERT_TRUE(l.ok) << l.err.to_string();
  for (const double dt : {0.001, 0.002, 0.004, 0.01, 0.02}) {
    const auto e = executive_of(l.cfg, dt);
    const boomrt::control::ReactionTimes& r = l.cfg.control.reaction;
    const auto covers = [&](std::uint32_t ticks, double seconds, const char* what) {
      EXPECT_GE(ticks * dt, seconds - 1e-12) << what << " at dt " << dt << ": reacts early";
      EXPECT_LT(ticks * dt, std::max(seconds, 0.0) + dt + 1e-12) << what << " at dt " << dt << ": reacts late";
      EXPECT_GE(ticks, 1U) << what;
    };
    covers(e.fault.stale_after_ticks, r.stale_after_s, "stale_after");
    covers(e.fault.startup_timeout_ticks, r.startup_timeout_s, "startup_timeout");
    covers(e.fault.init_valid_ticks, r.init_valid_s, "init_valid_time");
    covers(e.fault.recover_valid_ticks, r.recover_valid_s, "recover_valid_time");
    covers(e.fault.hold_max_ticks, r.hold_max_s, "hold_max");
    covers(e.fault.overrun_window_ticks, r.overrun_window_s, "overrun_window");
    covers(e.estimator.max_consecutive_rejects, r.estimator_lost_after_s, "lost_after");
    covers(e.estimator.reacquire_after_missed, r.estimator_reacquire_after_s, "reacquire_after");
    EXPECT_EQ(e.fault.input_max_age_ticks, 1U) << "input_max_age 0: this tick's sample only";
    EXPECT_EQ(boomrt::control::validate(e.fault), boomrt::control::FaultConfigError::kOk) << dt;
    EXPECT_EQ(boomrt::control::validate(e.estimator), boomrt::control::EstimatorConfigError::kOk) << dt;
  }
  // Exact multiples stay exact through floating point: 10 ms is 10 ticks at 1 kHz, 1 at 100 Hz.
  EXPECT_EQ(executive_of(l.cfg, 0.001).fault.stale_after_ticks, 10U);
  EXPECT_EQ(executive_of(l.cfg, 0.01).fault.stale_after_ticks, 1U);
  EXPECT_EQ(executive_of(l.cfg, 0.01).fault.hold_max_ticks, 50U);
}

// input_max_age counts whole periods of age on top of "arrived this tick".
TEST(ReactionTimeKeys, InputMaxAgeCountsWholePeriodsOnTopOfThisTick) {
  const Loaded l = load("input_age", with_line("input_max_age", "input_max_age = 0.001"));
  ASSERT_TRUE(l.ok) << l.err.to_string();
  EXPECT_EQ(executive_of(l.cfg, 0.001).fault.input_max_age_ticks, 2U);
  EXPECT_EQ(executive_of(l.cfg, 0.0005).fault.input_max_age_ticks, 3U);
  EXPECT_EQ(executive_of(l.cfg, 0.01).fault.input_max_age_ticks, 1U);  // younger than one period
  EXPECT_EQ(boomrt::control::validate(executive_of(l.cfg).fault), boomrt::control::FaultConfigError::kOk);
}

TEST(ReactionTimeKeys, BadTimesAreRefusedWithFileLineAndKey) {
  const struct {
    const char* value;
    const char* message;
  } cases[] = {
      {"0", "must be positive (got 0)"},
      {"-0.003", "must be positive (got -0.003"},
      {"\"five\"", "got a string"},
      {"[0.005]", "got an array"},
      {"nan", "finite"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const std::string line = std::string("reacquire_after = ") + c.value;
    const std::string text = with_line("reacquire_after", line);
    const Loaded l = load("bad" + std::to_string(k++), text);
    EXPECT_FALSE(l.ok) << line;
    const std::string prefix =
        l.path + ":" + std::to_string(line_of(text, line)) + ": control.estimator.reacquire_after: ";
    EXPECT_EQ(l.err.to_string().rfind(prefix, 0), 0U) << l.err.to_string();
    EXPECT_NE(l.err.to_string().find(c.message), std::string::npos) << l.err.to_string();
  }
}

TEST(ReactionTimeKeys, UnknownKeyListsTheEstimatorKeys) {
  const std::string text = with_line("reacquire_after", "reacquire_afterr = 0.005");
  const Loaded l = load("typo", text);
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(l.err.to_string(), l.path + ":" + std::to_string(line_of(text, "reacquire_afterr =")) +
                                   ": control.estimator.reacquire_afterr: unknown key (allowed here: bandwidth, "
                                   "max_step, lost_after, reacquire_after)");
}

}  // namespace
