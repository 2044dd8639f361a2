// boomrt-loopbench, boomrt-ecu and boomrt-cpu-gaps run as a user runs them: argument errors exit 2
// with a message; a short real loopbench run prints JSON with every key (its
// timing values are not asserted: the machines are noisy VMs); --version names each tool.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "boomrt/version.hpp"
#include "json_read.hpp"
#include "run_process.hpp"

namespace boomrt::test {
namespace {

TEST(LoopbenchTool, BadArgumentsExitTwoWithAMessage) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{}, {"--seconds"}, {"--seconds", "abc"}, {"--seconds", "0"}, {"--seconds", "1", "--rate", "-5"}, {"--seconds", "1", "--frobnicate"}, {"--seconds", "1", "--priority", "0"}, {"--rate", "1000"}, {"--seconds", "1", "--config", ""}, {"--seconds", "1", "--cpu", "1023"}}) {
    const ProcessResult r = run_tool(BOOMRT_LOOPBENCH_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << "args: " << command_line(args);
    EXPECT_NE(r.err.find("boomrt-loopbench: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("usage:"), std::string::npos);
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(LoopbenchTool, MissingConfigExitsTwo) {
  const ProcessResult r = run_tool(BOOMRT_LOOPBENCH_EXE, {"--seconds", "1", "--config", "/nonexistent/boom.toml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/boom.toml"), std::string::npos) << r.err;
}

TEST(LoopbenchTool, HelpExitsZero) {
  const ProcessResult r = run_tool(BOOMRT_LOOPBENCH_EXE, {"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--seconds"), std::string::npos);
}

void expect_summary(const Json& j, const std::string& name) {
  ASSERT_TRUE(j.contains(name)) << name;
  const Json& s = j.at(name);
  ASSERT_TRUE(s.is_object()) << name;
  for (const char* k : {"min", "mean", "p50", "p99", "p999", "max"}) {
    ASSERT_TRUE(s.contains(k)) << name << "." << k;
    EXPECT_TRUE(s.at(k).is_number()) << name << "." << k;
  }
  // Order statistics are ordered whatever the machine's noise.
  EXPECT_LE(s.at("min").get<double>(), s.at("p50").get<double>()) << name;
  EXPECT_LE(s.at("p50").get<double>(), s.at("p99").get<double>()) << name;
  EXPECT_LE(s.at("p99").get<double>(), s.at("p999").get<double>()) << name;
  EXPECT_LE(s.at("p999").get<double>(), s.at("max").get<double>()) << name;
}

TEST(LoopbenchTool, ShortRunPrintsJsonWithEveryKey) {
  const ProcessResult r = run_tool(BOOMRT_LOOPBENCH_EXE, {"--seconds", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = parse_json(r.out);
  ASSERT_TRUE(j.is_object()) << r.out;
  for (const char* k : {"ticks", "overruns", "allocations"}) {
    ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_TRUE(j.at(k).is_number()) << k;
  }
  EXPECT_EQ(j.at("ticks").get<double>(), 1000.0);      // 1 s at 1 kHz: the tick count is exact
  EXPECT_EQ(j.at("allocations").get<double>(), 0.0);   // the loop never allocates
  EXPECT_EQ(j.at("can_mismatches").get<double>(), 0.0);
  // The default (mixed) workload withholds samples; every other one arrives.
  EXPECT_EQ(j.at("workload"), "mixed");
  EXPECT_GT(j.at("can_samples_withheld").get<double>(), 0.0);
  EXPECT_EQ(j.at("can_samples_decoded").get<double>() + j.at("can_samples_withheld").get<double>(), 1000.0);
  expect_summary(j, "compute_us");
  // Per path class: the ticks of every class add up to the run's.
  ASSERT_TRUE(j.contains("compute_by_path_us"));
  ASSERT_TRUE(j.contains("ticks_by_path"));
  double classified = 0;
  for (const char* c : {"steady", "telemetry", "payload", "input_fault", "transition", "set_point", "replan"}) {
    ASSERT_TRUE(j.at("ticks_by_path").contains(c)) << c;
    ASSERT_TRUE(j.at("compute_by_path_us").contains(c)) << c;
    classified += j.at("ticks_by_path").at(c).get<double>();
  }
  EXPECT_EQ(classified, 1000.0);
  EXPECT_GT(j.at("ticks_by_path").at("input_fault").get<double>(), 0.0);  // the withheld samples' ticks
  expect_summary(j, "wake_latency_us");
  ASSERT_TRUE(j.contains("cyclictest"));
  if (!j.at("cyclictest").is_null()) {
    expect_summary(j, "cyclictest");
    EXPECT_TRUE(j.at("p99_wake_ratio").is_number());
  }
}

TEST(LoopbenchTool, NoCyclictestGivesNull) {
  const ProcessResult r = run_tool(BOOMRT_LOOPBENCH_EXE, {"--seconds", "0.1", "--json", "--no-cyclictest"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = parse_json(r.out);
  EXPECT_TRUE(j.at("cyclictest").is_null());
  EXPECT_EQ(j.at("ticks").get<double>(), 100.0);
}

TEST(LoopbenchTool, PrepareAheadPreparesOrCountsEveryTick) {
  const ProcessResult r = run_tool(BOOMRT_LOOPBENCH_EXE, {"--seconds", "0.2", "--json", "--no-cyclictest", "--prepare-lead-us", "100"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = parse_json(r.out);
  EXPECT_EQ(j.at("ticks").get<double>(), 200.0);
  EXPECT_EQ(j.at("prepare_lead_us").get<double>(), 100.0);
  // Each tick either woke ahead of its release and prepared, or woke too late.
  EXPECT_EQ(j.at("prepares").get<double>() + j.at("late_prepares").get<double>(), 200.0);
  EXPECT_EQ(j.at("allocations").get<double>(), 0.0);  // the copy in prepare() does not allocate
  EXPECT_EQ(j.at("can_mismatches").get<double>(), 0.0);
  EXPECT_GE(j.at("cpu").get<double>(), 0.0);  // pinned, to the CPU cyclictest would use
}

TEST(CpuGapsTool, BadArgumentsExitTwoAndARunReportsGaps) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{}, {"--seconds"}, {"--seconds", "0"}, {"--seconds", "x"}, {"--seconds", "1", "--cpu", "-1"}, {"--what"}}) {
    const ProcessResult r = run_tool(BOOMRT_CPU_GAPS_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << "args: " << command_line(args);
    EXPECT_NE(r.err.find("usage:"), std::string::npos) << r.err;
  }
  const ProcessResult r = run_tool(BOOMRT_CPU_GAPS_EXE, {"--seconds", "0.2", "--cpu", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("gaps per second:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("time lost in gaps"), std::string::npos) << r.out;
}

TEST(EcuTool, BadArgumentsExitTwo) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{}, {"--can"}, {"--can", "vcan0", "--rate", "0"}, {"--can", "vcan0", "--rate", "x"}, {"--can", "vcan0", "--what"}, {"--can", "vcan0", "--controller"}, {"--can", "vcan0", "--controller", "pid"}, {"--can", "vcan0", "--config", ""}}) {
    const ProcessResult r = run_tool(BOOMRT_ECU_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << "args: " << command_line(args);
    EXPECT_NE(r.err.find("boomrt-ecu: "), std::string::npos) << r.err;
  }
  const ProcessResult law = run_tool(BOOMRT_ECU_EXE, {"--can", "vcan0", "--controller", "pid"});
  EXPECT_NE(law.err.find("--controller needs pd, pd-gravity or computed-torque"), std::string::npos) << law.err;
  const ProcessResult help = run_tool(BOOMRT_ECU_EXE, {"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--can"), std::string::npos);
  EXPECT_NE(help.out.find("--controller"), std::string::npos);
}

TEST(EcuTool, UnusableCanInterfaceIsAClearErrorNotACrash) {
  // No such interface here (and no CAN in this kernel): exit 3 with the reason.
  const ProcessResult r = run_tool(BOOMRT_ECU_EXE, {"--can", "boomrtnone0", "--no-rt"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("cannot open CAN interface 'boomrtnone0'"), std::string::npos) << r.err;
  const ProcessResult longname = run_tool(BOOMRT_ECU_EXE, {"--can", "an_interface_name_too_long", "--no-rt"});
  EXPECT_EQ(longname.exit_code, 3);
  EXPECT_NE(longname.err.find("too long"), std::string::npos) << longname.err;
}

TEST(EcuTool, BadConfigExitsTwo) {
  const ProcessResult r = run_tool(BOOMRT_ECU_EXE, {"--can", "vcan0", "--config", "/nonexistent.toml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent.toml"), std::string::npos) << r.err;
}

TEST(PlatformTools, VersionPrintsTheToolNameAndTheProjectVersion) {
  const std::pair<const char*, const char*> tools[] = {
      {BOOMRT_ECU_EXE, "boomrt-ecu"}, {BOOMRT_LOOPBENCH_EXE, "boomrt-loopbench"}, {BOOMRT_CPU_GAPS_EXE, "boomrt-cpu-gaps"}};
  for (const auto& [exe, name] : tools) {
    const ProcessResult r = run_tool(exe, {"--version"});
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_EQ(r.out, std::string(name) + " " + BOOMRT_VERSION_STRING + "\n");
  }
}

}  // namespace
}  // namespace boomrt::test
