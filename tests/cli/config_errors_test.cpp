// Each kind of bad machine file gets one clear line naming the file, the line and
// the key path, and exit code 2, from `boomrt dynamics` as a user runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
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

// One bad machine file: the default file with one edit, and the one line of error
// the tool must print for it.
struct BadFile {
  const char* name;      // the case's (and its temporary file's) name
  const char* from;      // the default file's text that is replaced; "" appends `to` instead
  const char* to;
  int nth;               // which occurrence of `from` (1-based)
  const char* line_of;   // the reported line is the one holding this text...
  int line_nth;          // ...in its nth occurrence
  const char* key;       // the key path the message names
  const char* message;   // a fragment of the message
};

void PrintTo(const BadFile& c, std::ostream* os) { *os << c.name; }

const BadFile kBadFiles[] = {
    // Keys: missing (reported at its table's line), unknown, unknown table.
    {"missing", "mass = 250.0                     # (A)\n", "", 1, "[[boom.joints]]", 2, "boom.joints[1].mass", "missing key"},
    {"unknown", "mass = 250.0", "mass = 250.0\nmas = 3.0", 1, "mas = 3.0", 1, "boom.joints[1].mas", "unknown key"},
    {"unknown_table", "", "\n[trailer]\nmass = 1.0\n", 1, "[trailer]", 1, "trailer", "unknown key"},
    // Values: type, finiteness, sign, inertia, axis, limits, vector lengths.
    {"wrong_type", "mass = 250.0", "mass = \"heavy\"", 1, "mass = \"heavy\"", 1, "boom.joints[1].mass", "expected a number, got a string"},
    {"nan", "a = 2.534", "a = nan", 1, "a = nan", 1, "boom.joints[2].a", "not finite"},
    {"inf", "sprung_mass = 5000.0", "sprung_mass = inf", 1, "sprung_mass = inf", 1, "truck.sprung_mass", "not finite"},
    {"negative_mass", "mass = 180.0", "mass = -180.0", 1, "mass = -180.0", 1, "boom.joints[2].mass", "must be positive"},
    {"zero_mass", "mass = 180.0", "mass = 0", 1, "mass = 0", 1, "boom.joints[2].mass", "must be positive"},
    {"not_pd", "inertia = [2.8125, 135.18, 135.18]", "inertia = [2.8125, -135.18, 135.18]", 1, "inertia = [2.8125, -135.18", 1, "boom.joints[1].inertia", "not positive definite"},
    // Six values whose products of inertia make the tensor indefinite.
    {"not_pd6", "inertia = [2.8125, 135.18, 135.18]", "inertia = [10, 10, 10, 20, 0, 0]", 1, "inertia = [10, 10, 10, 20", 1, "boom.joints[1].inertia", "not positive definite"},
    {"triangle", "inertia = [2.8125, 135.18, 135.18]", "inertia = [1.0, 1.0, 135.18]", 1, "inertia = [1.0, 1.0, 135.18]", 1, "boom.joints[1].inertia", "triangle inequality"},
    {"axis", "axis = [1.0, 0.0, 0.0]", "axis = [0.0, 0.0, 0.0]", 1, "axis = [0.0, 0.0, 0.0]", 1, "boom.joints[3].axis", "zero length"},
    {"limits", "limits = [0.0, 1.2]", "limits = [1.2, 0.0]", 1, "limits = [1.2, 0.0]", 1, "boom.joints[3].limits", "min > max"},
    {"com_len", "com = [1.267, 0.0, 0.0]", "com = [1.267, 0.0]", 1, "com = [1.267, 0.0]", 1, "boom.joints[1].com", "expected 3 numbers, got 2"},
    {"kp_len", "kp = [95000.0, 85500.0, 62000.0, 40000.0, 37000.0]", "kp = [95000.0, 85500.0]", 1, "kp = [95000.0, 85500.0]", 1, "control.kp", "expected 5 numbers, got 2"},
    // The truck's tables, key by key.
    {"rear_track", "track = 1.90", "track = 0.0", 2, "track = 0.0", 1, "truck.rear.track", "must be positive"},
    {"truck_unknown", "tire_rate = 750.0e3", "tire_rate = 750.0e3\ntyre_rate = 1.0", 1, "tyre_rate = 1.0", 1, "truck.front.tyre_rate", "unknown key"},
    {"damping", "damping = 12.0e3", "damping = -1.0", 1, "damping = -1.0", 1, "truck.rear.damping", "must not be negative"},
    {"threshold", "min_load_ratio = 0.10", "min_load_ratio = -0.5", 1, "min_load_ratio = -0.5", 1, "truck.stability.min_load_ratio", "must not be negative"},
    // Payload and a revolute joint given an axis.
    {"payload", "mass = 159.0", "mass = -1.0", 1, "mass = -1.0", 1, "boom.payload.mass", "must not be negative"},
    {"revolute_axis", "theta = 0.0\nlimits = [0.0, 1.5707963267948966]", "theta = 0.0\naxis = [1.0, 0.0, 0.0]\nlimits = [0.0, 1.5707963267948966]", 1, "axis = [1.0, 0.0, 0.0]", 1, "boom.joints[1].axis", "only prismatic joints take an axis"},
    // The control law: one of the three, a string; booleans are booleans.
    {"law", "law = \"pd-gravity\"", "law = \"pid\"", 1, "law = \"pid\"", 1, "control.law", "expected \"pd\", \"pd-gravity\" or \"computed-torque\", got \"pid\""},
    {"law_type", "law = \"pd-gravity\"", "law = 2", 1, "law = 2", 1, "control.law", "expected a string, got an integer"},
    {"lean_type", "compensate_truck_lean = true", "compensate_truck_lean = 1", 1, "compensate_truck_lean = 1", 1, "control.compensate_truck_lean", "expected true or false, got an integer"},
    // Effort limits and the estimator, per joint.
    {"effort_max", "effort_max = [2.0e5, 2.0e5,", "effort_max = [2.0e5, -1.0,", 1, "effort_max = [2.0e5, -1.0,", 1, "control.effort_max[1]", "must be positive (got -1)"},
    {"bandwidth", "bandwidth = [50.0, 50.0, 50.0,", "bandwidth = [50.0, 50.0, 0.0,", 1, "bandwidth = [50.0, 50.0, 0.0,", 1, "control.estimator.bandwidth[2]", "must be positive (got 0)"},
    {"lost_after", "lost_after = 0.05", "lost_after = 0", 1, "lost_after = 0", 1, "control.estimator.lost_after", "must be positive"},
    {"qd_max", "qd_max = [0.5, 0.5, 0.5, 0.2, 0.5]", "qd_max = [0.5, 0.5, 0.5, 0.2]", 1, "qd_max = [0.5, 0.5, 0.5, 0.2]", 1, "control.reference.qd_max", "expected 5 numbers, got 4"},
    {"estimator_unknown", "max_step = [0.05,", "max_stepp = [0.05,", 1, "max_stepp", 1, "control.estimator.max_stepp", "unknown key (allowed here: bandwidth, max_step, lost_after, reacquire_after)"},
    // The input age must be below the estimator's reacquire time.
    {"input_age_long", "input_max_age = 0.0", "input_max_age = 0.005", 1, "input_max_age = 0.005", 1, "control.fault.input_max_age", "input_max_age (0.005 s) must be below control.estimator.reacquire_after (0.005 s)"},
    {"input_age_negative", "input_max_age = 0.0", "input_max_age = -0.001", 1, "input_max_age = -0.001", 1, "control.fault.input_max_age", "must not be negative"},
    // The envelope's warning must exceed its limit.
    {"envelope", "warning_margin = 0.30", "warning_margin = 0.05", 1, "warning_margin = 0.05", 1, "control.envelope.warning_margin", "warning_margin (0.05) must exceed limit_margin (0.1)"},
    {"lookahead", "lookahead = 0.5", "lookahead = -0.5", 1, "lookahead = -0.5", 1, "control.envelope.lookahead", "must not be negative"},
    // Fault times are seconds, and consistent.
    {"hold_max", "hold_max = 0.5", "hold_max = 0", 1, "hold_max = 0", 1, "control.fault.hold_max", "must be positive"},
    {"init_valid", "init_valid_time = 0.020", "init_valid_time = 3.0", 1, "init_valid_time = 3.0", 1, "control.fault.init_valid_time", "init_valid_time (3 s) must be below startup_timeout (2 s): RUN could never be reached"},
    {"overrun_limit", "overrun_limit = 5", "overrun_limit = 5000", 1, "overrun_limit = 5000", 1, "control.fault.overrun_limit", "must be an integer in [1, 4096] (got 5000)"},
    {"overrun_window", "overrun_window = 1.0", "overrun_window = 5.0", 1, "overrun_window = 5.0", 1, "control.fault.overrun_window", "must be at most 4.096 s"},
    {"fault_unknown", "hold_max = 0.5", "hold_max = 0.5\nstale_time = 3", 1, "stale_time = 3", 1, "control.fault.stale_time", "unknown key"},
    {"stale_type", "stale_after = 0.010", "stale_after = \"10 ms\"", 1, "stale_after = \"10 ms\"", 1, "control.fault.stale_after", "got a string"},
    // A file of the tick-count era is refused with the key's replacement and its value
    // in seconds at 1 kHz, not as merely unknown.
    {"stale_ticks", "stale_after = 0.010", "stale_after_ticks = 10", 1, "stale_after_ticks = 10", 1, "control.fault.stale_after_ticks", "thresholds are in seconds now: use stale_after [s] (10 ticks at 1 kHz = 0.01 s)"},
    {"max_rejects", "lost_after = 0.05", "max_rejects = 50", 1, "max_rejects = 50", 1, "control.estimator.max_rejects", "use lost_after [s] (50 ticks at 1 kHz = 0.05 s)"},
};

class BadMachineFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadMachineFile, IsRefusedWithOneLineNamingTheLineAndTheKey) {
  const BadFile& c = GetParam();
  const std::string text = *c.from == '\0' ? read_file(kDefault) + c.to : edited(c.from, c.to, c.nth);
  expect_config_error(c.name, text, line_of(text, c.line_of, c.line_nth), c.key, c.message);
}

INSTANTIATE_TEST_SUITE_P(ConfigErrors, BadMachineFile, ::testing::ValuesIn(kBadFiles),
                         [](const ::testing::TestParamInfo<BadFile>& row) { return std::string(row.param.name); });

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
