// `boomrt dynamics` as a user runs it: both spellings of negative values, JSON at
// full precision equal to the library's own numbers, and clear errors (exit 2) for
// wrong lengths, non-numbers and out-of-limit joints.
#include <cmath>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "json_read.hpp"
#include "run_cli.hpp"

namespace boomrt::test {
namespace {

const std::string kConfig = std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml";
const std::string kPaper = std::string(BOOMRT_SOURCE_DIR) + "/config/paper_4joint.toml";

template <int N>
Model<double, N> load(const std::string& path) {
  config::MachineConfig<N> cfg;
  config::ConfigError err;
  EXPECT_TRUE(config::load_machine<N>(path, cfg, err)) << err.to_string();
  Model<double, N> m;
  EXPECT_TRUE(build_model(cfg.boom, m).ok());
  return m;
}

// The JSON carries 17 significant digits, so a double goes out and comes back the
// same. The test's own RNE and the tool's are two compilations, and aarch64 compilers
// fuse multiply-adds differently per inlining site: the values agree to 1e-13 relative
// there and to the bit on x86-64.
void expect_same_double(double json, double library) {
  EXPECT_NEAR(json, library, 1e-13 * std::fmax(1.0, std::fabs(library)));
#if defined(__x86_64__)
  EXPECT_EQ(json, library);
#endif
}

TEST(Cli, JsonHoldsTheLibrarysNumbersToTheLastBit) {
  const CliResult r = run_cli({"dynamics", "--config", kConfig, "--q", "-0.2,0.5,0.3,0.6,-0.4", "--qd", "0.1,-0.2,0.3,0.05,0.2", "--qdd=0.5,-0.5,0.2,0.1,-0.3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "exactly one JSON object on one line";
  EXPECT_EQ(r.out.front(), '{');
  const Model<double, 5> m = load<5>(kConfig);
  Data<double, 5> data;
  VecN<double, 5> q, qd, qdd;
  q << -0.2, 0.5, 0.3, 0.6, -0.4;
  qd << 0.1, -0.2, 0.3, 0.05, 0.2;
  qdd << 0.5, -0.5, 0.2, 0.1, -0.3;
  const VecN<double, 5> tau = rnea(m, data, q, qd, qdd);
  const Wrench<double> mount = mount_wrench(data);
  const Wrench<double> cg = cg_wrench(m, mount);
  const Json j = parse_json(r.out);
  const std::vector<double> jtau = numbers(j.at("tau"));
  ASSERT_EQ(jtau.size(), 5u) << r.out;
  for (int i = 0; i < 5; ++i) expect_same_double(jtau[static_cast<std::size_t>(i)], tau[i]);
  const std::vector<double> mf = numbers(j.at("mount_wrench").at("force"));
  const std::vector<double> mm = numbers(j.at("mount_wrench").at("moment"));
  const std::vector<double> cf = numbers(j.at("cg_wrench").at("force"));
  const std::vector<double> cm = numbers(j.at("cg_wrench").at("moment"));
  ASSERT_EQ(mf.size(), 3u);
  ASSERT_EQ(mm.size(), 3u);
  ASSERT_EQ(cf.size(), 3u);
  ASSERT_EQ(cm.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    expect_same_double(mf[i], mount.force_N[static_cast<Eigen::Index>(i)]);
    expect_same_double(mm[i], mount.moment_Nm[static_cast<Eigen::Index>(i)]);
    expect_same_double(cf[i], cg.force_N[static_cast<Eigen::Index>(i)]);
    expect_same_double(cm[i], cg.moment_Nm[static_cast<Eigen::Index>(i)]);
  }
}

TEST(Cli, NegativeValuesWorkInBothSpellings) {
  const CliResult a = run_cli({"dynamics", "--config", kConfig, "--q", "-0.2,0.5,0.3,0.6,-0.4", "--json"});
  const CliResult b = run_cli({"dynamics", "--config", kConfig, "--q=-0.2,0.5,0.3,0.6,-0.4", "--json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(parse_json(a.out).at("q").at(0).get<double>(), -0.2);
}

TEST(Cli, FourJointConfigUsesTheFourJointModel) {
  const CliResult r = run_cli({"dynamics", "--config", kPaper, "--q", "0,0.261799,0,0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Model<double, 4> m = load<4>(kPaper);
  Data<double, 4> data;
  VecN<double, 4> q(0, 0.261799, 0, 0);
  const VecN<double, 4> tau = rnea(m, data, q, VecN<double, 4>::Zero().eval(), VecN<double, 4>::Zero().eval());
  const std::vector<double> jtau = numbers(parse_json(r.out).at("tau"));
  ASSERT_EQ(jtau.size(), 4u);
  for (int i = 0; i < 4; ++i) expect_same_double(jtau[static_cast<std::size_t>(i)], tau[i]);
}

TEST(Cli, TableOutputNamesJointsAndWrenches) {
  const CliResult r = run_cli({"dynamics", "--config", kConfig, "--q", "0,0.261799,0,0,0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* word : {"turntable", "lower_boom", "extension", "bucket", "mount wrench", "CG wrench"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

void expect_usage_error(const std::vector<std::string>& args, const std::string& message) {
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << command_line(args) << "\n" << r.out;
  EXPECT_NE(r.err.find(message), std::string::npos) << command_line(args) << "\nstderr: " << r.err;
}

TEST(Cli, WrongVectorLengthIsAClearError) {
  expect_usage_error({"dynamics", "--config", kConfig, "--q", "0,0.2,0"}, "--q: expected 5 comma-separated numbers, got 3");
  expect_usage_error({"dynamics", "--config", kConfig, "--q", "0,0.2,0,0,0", "--qd", "1,2"},
                     "--qd: expected 5 comma-separated numbers, got 2");
}

TEST(Cli, NonNumbersAreRefused) {
  expect_usage_error({"dynamics", "--config", kConfig, "--q", "0,abc,0,0,0"}, "--q: 'abc' is not a finite number (entry 2)");
  expect_usage_error({"dynamics", "--config", kConfig, "--q", "0,nan,0,0,0"}, "'nan' is not a finite number");
  expect_usage_error({"dynamics", "--config", kConfig, "--q", "0,0.2,,0,0"}, "'' is not a finite number (entry 3)");
}

TEST(Cli, OutOfLimitJointsFailUnlessAllowed) {
  expect_usage_error({"dynamics", "--config", kConfig, "--q", "0,2.0,0,0,0"},
                     "--q entry 2 (lower_boom) = 2 is outside its limits");
  const CliResult r = run_cli({"dynamics", "--config", kConfig, "--q", "0,2.0,0,0,0", "--allow-out-of-limits", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(numbers(parse_json(r.out).at("tau")).size(), 5u);
}

TEST(Cli, UnknownOptionsAndMissingValuesAreRefused) {
  expect_usage_error({"dynamics", "--config", kConfig, "--q", "0,0,0,0,0", "--frobnicate"}, "unknown option --frobnicate");
  expect_usage_error({"dynamics", "--config", kConfig, "--q"}, "option --q needs a value");
  expect_usage_error({"dynamics", "--config", kConfig}, "--q is required");
  expect_usage_error({"nosuchcommand"}, "unknown command 'nosuchcommand'");
}

TEST(Cli, HelpOnEveryLevel) {
  const CliResult top = run_cli({"--help"});
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("dynamics"), std::string::npos);
  const CliResult sub = run_cli({"dynamics", "--help"});
  EXPECT_EQ(sub.exit_code, 0);
  EXPECT_NE(sub.out.find("--qdd"), std::string::npos);
}

}  // namespace
}  // namespace boomrt::test
