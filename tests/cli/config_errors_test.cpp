// Each kind of bad machine file gets one clear line naming the file, the line and
// the key path, and exit code 2, from `boomrt dynamics` as a user runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "run_cli.hpp"

namespace boomrt::test {
namespace {

const std::string kDefault = std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml";

// `boomrt dynamics --config PATH` at a pose inside every limit.
CliResult dynamics(const std::string& path) { return run_cli({"dynamics", "--config", path, "--q", "0,0.261799,0,0,0"}); }

// The default file with the n-th occurrence (1-based) of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to, int nth = 1) {
  std::string text = read_file(kDefault);
  std::size_t at = std::string::npos, pos = 0;
  for (int i = 0; i < nth; ++i) {
    at = text.find(from, pos);
    if (at == std::string::npos) break;
    pos = at + 1;
  }
  EXPECT_NE(at, std::string::npos) << "the default config no longer contains '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int line_of(const std::string& text, const std::string& needle, int nth = 1) {
  std::size_t at = 0, pos = 0;
  for (int i = 0; i < nth; ++i) {
    at = text.find(needle, pos);
    pos = at + 1;
  }
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// Writes `text`, runs the tool on it, and expects exit 2 with exactly one line
// "PATH:LINE: KEY: ...MESSAGE...".
void expect_config_error(const std::string& name, const std::string& text, int line,
                         const std::string& key, const std::string& message) {
  const std::string path = write_temp(name + ".toml", text);
  const CliResult r = dynamics(path);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string prefix = path + ":" + std::to_string(line) + ": " + key + ": ";
  EXPECT_NE(r.err.find(prefix), std::string::npos) << "stderr was: " << r.err << "expected prefix: " << prefix;
  EXPECT_NE(r.err.find(message), std::string::npos) << "stderr was: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(ConfigErrors, DefaultConfigLoads) {
  const CliResult r = dynamics(kDefault);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(ConfigErrors, MissingKeyNamesTheTableLine) {
  const std::string text = edited("mass = 250.0                     # (A)\n", "");
  expect_config_error("missing", text, line_of(text, "[[boom.joints]]", 2), "boom.joints[1].mass", "missing key");
}

TEST(ConfigErrors, UnknownKey) {
  const std::string text = edited("mass = 250.0", "mass = 250.0\nmas = 3.0");
  expect_config_error("unknown", text, line_of(text, "mas = 3.0"), "boom.joints[1].mas", "unknown key");
}

TEST(ConfigErrors, UnknownTopLevelTable) {
  const std::string text = read_file(kDefault) + "\n[trailer]\nmass = 1.0\n";
  expect_config_error("unknown_table", text, line_of(text, "[trailer]"), "trailer", "unknown key");
}

TEST(ConfigErrors, WrongType) {
  const std::string text = edited("mass = 250.0", "mass = \"heavy\"");
  expect_config_error("wrong_type", text, line_of(text, "mass = \"heavy\""), "boom.joints[1].mass",
                      "expected a number, got a string");
}

TEST(ConfigErrors, NonFiniteNumber) {
  const std::string text = edited("a = 2.534", "a = nan");
  expect_config_error("nan", text, line_of(text, "a = nan"), "boom.joints[2].a", "not finite");
  const std::string text2 = edited("sprung_mass = 5000.0", "sprung_mass = inf");
  expect_config_error("inf", text2, line_of(text2, "sprung_mass = inf"), "truck.sprung_mass", "not finite");
}

TEST(ConfigErrors, NegativeOrZeroMass) {
  const std::string text = edited("mass = 180.0", "mass = -180.0");
  expect_config_error("negative_mass", text, line_of(text, "mass = -180.0"), "boom.joints[2].mass",
                      "must be positive");
  const std::string text2 = edited("mass = 180.0", "mass = 0");
  expect_config_error("zero_mass", text2, line_of(text2, "mass = 0"), "boom.joints[2].mass", "must be positive");
}

TEST(ConfigErrors, InertiaNotPositiveDefinite) {
  const std::string text = edited("inertia = [2.8125, 135.18, 135.18]", "inertia = [2.8125, -135.18, 135.18]");
  expect_config_error("not_pd", text, line_of(text, "inertia = [2.8125, -135.18"), "boom.joints[1].inertia",
                      "not positive definite");
  // Six values whose products of inertia make the tensor indefinite.
  const std::string text2 = edited("inertia = [2.8125, 135.18, 135.18]", "inertia = [10, 10, 10, 20, 0, 0]");
  expect_config_error("not_pd6", text2, line_of(text2, "inertia = [10, 10, 10, 20"), "boom.joints[1].inertia",
                      "not positive definite");
}

TEST(ConfigErrors, InertiaBreaksTheTriangleInequality) {
  const std::string text = edited("inertia = [2.8125, 135.18, 135.18]", "inertia = [1.0, 1.0, 135.18]");
  expect_config_error("triangle", text, line_of(text, "inertia = [1.0, 1.0, 135.18]"), "boom.joints[1].inertia",
                      "triangle inequality");
}

TEST(ConfigErrors, ZeroLengthPrismaticAxis) {
  const std::string text = edited("axis = [1.0, 0.0, 0.0]", "axis = [0.0, 0.0, 0.0]");
  expect_config_error("axis", text, line_of(text, "axis = [0.0, 0.0, 0.0]"), "boom.joints[3].axis", "zero length");
}

TEST(ConfigErrors, LimitsWithMinAboveMax) {
  const std::string text = edited("limits = [0.0, 1.2]", "limits = [1.2, 0.0]");
  expect_config_error("limits", text, line_of(text, "limits = [1.2, 0.0]"), "boom.joints[3].limits", "min > max");
}

TEST(ConfigErrors, WrongVectorLength) {
  const std::string text = edited("com = [1.267, 0.0, 0.0]", "com = [1.267, 0.0]");
  expect_config_error("com_len", text, line_of(text, "com = [1.267, 0.0]"), "boom.joints[1].com",
                      "expected 3 numbers, got 2");
}

TEST(ConfigErrors, GainCountMustMatchTheJoints) {
  const std::string text = edited("kp = [95000.0, 85500.0, 62000.0, 40000.0, 37000.0]", "kp = [95000.0, 85500.0]");
  expect_config_error("kp_len", text, line_of(text, "kp = [95000.0, 85500.0]"), "control.kp",
                      "expected 5 numbers, got 2");
}

TEST(ConfigErrors, JointCountDifferentFromTheCompiledN) {
  // The library refuses a file whose joint count is not the compiled N...
  config::MachineConfig<5> cfg;
  config::ConfigError err;
  const std::string four = std::string(BOOMRT_SOURCE_DIR) + "/config/paper_4joint.toml";
  EXPECT_FALSE(config::load_machine<5>(four, cfg, err));
  EXPECT_EQ(err.key_path, "boom.joints");
  EXPECT_NE(err.message.find("this build expects 5 joints, the file has 4"), std::string::npos) << err.message;
  EXPECT_GT(err.line, 0);
  // ...and the tool, built for 4 and 5 joints, refuses any other count.
  std::string three = read_file(kDefault);
  for (int k = 0; k < 2; ++k) {
    const std::size_t a = three.find("[[boom.joints]]");
    const std::size_t b = three.find("[[boom.joints]]", a + 1);
    three.erase(a, b - a);
  }
  const std::string path = write_temp("three_joints.toml", three);
  const CliResult r = run_cli({"dynamics", "--config", path, "--q", "0,0,0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ": boom.joints: 3 joints; this build supports booms of 4 or 5 joints"),
            std::string::npos)
      << r.err;
}

TEST(ConfigErrors, SyntaxErrorAndMissingFile) {
  const std::string text = edited("mass = 250.0", "mass = = 250.0");
  const std::string path = write_temp("syntax.toml", text);
  const CliResult r = dynamics(path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ":" + std::to_string(line_of(text, "mass = = 250.0")) + ": TOML syntax error"),
            std::string::npos)
      << r.err;
  const CliResult m = dynamics("/nonexistent/boom.toml");
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("/nonexistent/boom.toml: cannot read file"), std::string::npos) << m.err;
}

TEST(ConfigErrors, TruckTablesAreCheckedKeyByKey) {
  const std::string text = edited("track = 1.90", "track = 0.0", 2);
  expect_config_error("rear_track", text, line_of(text, "track = 0.0"), "truck.rear.track", "must be positive");
  const std::string text2 = edited("tire_rate = 750.0e3", "tire_rate = 750.0e3\ntyre_rate = 1.0");
  expect_config_error("truck_unknown", text2, line_of(text2, "tyre_rate = 1.0"), "truck.front.tyre_rate",
                      "unknown key");
  const std::string text3 = edited("damping = 12.0e3", "damping = -1.0");
  expect_config_error("damping", text3, line_of(text3, "damping = -1.0"), "truck.rear.damping", "must not be negative");
  const std::string text4 = edited("min_load_ratio = 0.10", "min_load_ratio = -0.5");
  expect_config_error("threshold", text4, line_of(text4, "min_load_ratio = -0.5"), "truck.stability.min_load_ratio",
                      "must not be negative");
}

TEST(ConfigErrors, NegativePayloadAndRevoluteAxis) {
  const std::string text = edited("mass = 159.0", "mass = -1.0");
  expect_config_error("payload", text, line_of(text, "mass = -1.0"), "boom.payload.mass", "must not be negative");
  const std::string text2 = edited("theta = 0.0\nlimits = [0.0, 1.5707963267948966]",
                                   "theta = 0.0\naxis = [1.0, 0.0, 0.0]\nlimits = [0.0, 1.5707963267948966]");
  expect_config_error("revolute_axis", text2, line_of(text2, "axis = [1.0, 0.0, 0.0]"), "boom.joints[1].axis",
                      "only prismatic joints take an axis");
}

TEST(ConfigErrors, ControlLawMustBeOneOfTheThree) {
  const std::string text = edited("law = \"pd-gravity\"", "law = \"pid\"");
  expect_config_error("law", text, line_of(text, "law = \"pid\""), "control.law",
                      "expected \"pd\", \"pd-gravity\" or \"computed-torque\", got \"pid\"");
  const std::string text2 = edited("law = \"pd-gravity\"", "law = 2");
  expect_config_error("law_type", text2, line_of(text2, "law = 2"), "control.law", "expected a string, got an integer");
  const std::string text3 = edited("compensate_truck_lean = true", "compensate_truck_lean = 1");
  expect_config_error("lean_type", text3, line_of(text3, "compensate_truck_lean = 1"), "control.compensate_truck_lean",
                      "expected true or false, got an integer");
}

TEST(ConfigErrors, EffortLimitsAndEstimatorPerJoint) {
  const std::string text = edited("effort_max = [2.0e5, 2.0e5,", "effort_max = [2.0e5, -1.0,");
  expect_config_error("effort_max", text, line_of(text, "effort_max = [2.0e5, -1.0,"), "control.effort_max[1]",
                      "must be positive (got -1)");
  const std::string text2 = edited("bandwidth = [50.0, 50.0, 50.0,", "bandwidth = [50.0, 50.0, 0.0,");
  expect_config_error("bandwidth", text2, line_of(text2, "bandwidth = [50.0, 50.0, 0.0,"),
                      "control.estimator.bandwidth[2]", "must be positive (got 0)");
  const std::string text3 = edited("lost_after = 0.05", "lost_after = 0");
  expect_config_error("lost_after", text3, line_of(text3, "lost_after = 0"), "control.estimator.lost_after",
                      "must be positive");
  const std::string text4 = edited("qd_max = [0.5, 0.5, 0.5, 0.2, 0.5]", "qd_max = [0.5, 0.5, 0.5, 0.2]");
  expect_config_error("qd_max", text4, line_of(text4, "qd_max = [0.5, 0.5, 0.5, 0.2]"), "control.reference.qd_max",
                      "expected 5 numbers, got 4");
  const std::string text5 = edited("max_step = [0.05,", "max_stepp = [0.05,");
  expect_config_error("estimator_unknown", text5, line_of(text5, "max_stepp"), "control.estimator.max_stepp",
                      "unknown key (allowed here: bandwidth, max_step, lost_after, reacquire_after)");
}

TEST(ConfigErrors, InputAgeMustBeBelowTheEstimatorsReacquireTime) {
  const std::string text = edited("input_max_age = 0.0", "input_max_age = 0.005");
  expect_config_error("input_age_long", text, line_of(text, "input_max_age = 0.005"), "control.fault.input_max_age",
                      "input_max_age (0.005 s) must be below control.estimator.reacquire_after (0.005 s)");
  const std::string text2 = edited("input_max_age = 0.0", "input_max_age = -0.001");
  expect_config_error("input_age_negative", text2, line_of(text2, "input_max_age = -0.001"),
                      "control.fault.input_max_age", "must not be negative");
}

TEST(ConfigErrors, EnvelopeWarningMustExceedTheLimit) {
  const std::string text = edited("warning_margin = 0.30", "warning_margin = 0.05");
  expect_config_error("envelope", text, line_of(text, "warning_margin = 0.05"), "control.envelope.warning_margin",
                      "warning_margin (0.05) must exceed limit_margin (0.1)");
  const std::string text2 = edited("lookahead = 0.5", "lookahead = -0.5");
  expect_config_error("lookahead", text2, line_of(text2, "lookahead = -0.5"), "control.envelope.lookahead",
                      "must not be negative");
}

TEST(ConfigErrors, FaultTimesAreSecondsAndConsistent) {
  const std::string text = edited("hold_max = 0.5", "hold_max = 0");
  expect_config_error("hold_max", text, line_of(text, "hold_max = 0"), "control.fault.hold_max", "must be positive");
  const std::string text2 = edited("init_valid_time = 0.020", "init_valid_time = 3.0");
  expect_config_error("init_valid", text2, line_of(text2, "init_valid_time = 3.0"), "control.fault.init_valid_time",
                      "init_valid_time (3 s) must be below startup_timeout (2 s): RUN could never be reached");
  const std::string text3 = edited("overrun_limit = 5", "overrun_limit = 5000");
  expect_config_error("overrun_limit", text3, line_of(text3, "overrun_limit = 5000"), "control.fault.overrun_limit",
                      "must be an integer in [1, 4096] (got 5000)");
  const std::string text4 = edited("overrun_window = 1.0", "overrun_window = 5.0");
  expect_config_error("overrun_window", text4, line_of(text4, "overrun_window = 5.0"), "control.fault.overrun_window",
                      "must be at most 4.096 s");
  const std::string text5 = edited("hold_max = 0.5", "hold_max = 0.5\nstale_time = 3");
  expect_config_error("fault_unknown", text5, line_of(text5, "stale_time = 3"), "control.fault.stale_time",
                      "unknown key");
  const std::string text6 = edited("stale_after = 0.010", "stale_after = \"10 ms\"");
  expect_config_error("stale_type", text6, line_of(text6, "stale_after = \"10 ms\""), "control.fault.stale_after",
                      "got a string");
}

// A file of the tick-count era is refused with the key's replacement and its value
// in seconds at 1 kHz, not as merely unknown.
TEST(ConfigErrors, TickCountKeysNameTheirReplacementInSeconds) {
  const std::string text = edited("stale_after = 0.010", "stale_after_ticks = 10");
  expect_config_error("stale_ticks", text, line_of(text, "stale_after_ticks = 10"), "control.fault.stale_after_ticks",
                      "thresholds are in seconds now: use stale_after [s] (10 ticks at 1 kHz = 0.01 s)");
  const std::string text2 = edited("lost_after = 0.05", "max_rejects = 50");
  expect_config_error("max_rejects", text2, line_of(text2, "max_rejects = 50"), "control.estimator.max_rejects",
                      "use lost_after [s] (50 ticks at 1 kHz = 0.05 s)");
}

TEST(ConfigErrors, ControlSubTablesAreOptionalWithDocumentedDefaults) {
  std::string text = read_file(kDefault);
  const std::size_t at = text.find("\n[control.estimator]");
  ASSERT_NE(at, std::string::npos);
  text.erase(at);  // [control.estimator] to the end of the file: every control sub-table
  const std::size_t law = text.find("law = ");
  text.erase(law, text.find('\n', law) - law);
  const std::string path = write_temp("control_defaults.toml", text);
  const CliResult r = dynamics(path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  config::MachineConfig<5> cfg;
  config::ConfigError err;
  ASSERT_TRUE(config::load_machine<5>(path, cfg, err)) << err.to_string();
  Model<double, 5> model;
  ASSERT_TRUE(config::build_model_from(cfg, model, err));
  const ecu::ExecutiveConfig<double, 5> e = config::executive_config_from(cfg, model, 0.002);
  EXPECT_EQ(e.dt_s, 0.002);
  EXPECT_EQ(e.controller, ecu::ControllerKind::kPdGravity);
  EXPECT_EQ(e.estimator.bandwidth_hz[0], 20.0);
  EXPECT_EQ(e.reference.qd_max[3], 0.2);  // prismatic extension
  EXPECT_EQ(e.reference.qd_max[1], 0.5);
  EXPECT_EQ(e.envelope.warning_margin, 0.30);
  EXPECT_EQ(e.fault.startup_timeout_ticks, 1000U);  // the default 2 s at this 2 ms period
  EXPECT_EQ(e.reference.q_max[3], model.q_max[3]);  // joint limits from the model
  EXPECT_EQ(e.pd.kd[4], 9000.0);
}

}  // namespace
}  // namespace boomrt::test
