// boomrt-loopbench's pieces in process: argument checking and cyclictest's output.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cyclictest_runner.hpp"
#include <utility>

#include "loopbench_options.hpp"

namespace boomrt::loopbench {
namespace {

ParseOutcome parse(std::vector<const char*> args, LoopbenchOptions& o, std::string& err) {
  args.insert(args.begin(), "boomrt-loopbench");
  return parse_loopbench_args(static_cast<int>(args.size()), args.data(), o, err);
}

TEST(LoopbenchOptions, ValidArguments) {
  LoopbenchOptions o;
  std::string err;
  ASSERT_EQ(parse({"--seconds", "2.5", "--rate", "500", "--rt", "--json", "--priority", "70", "--cpu", "1"}, o, err),
            ParseOutcome::kRun)
      << err;
  EXPECT_DOUBLE_EQ(o.seconds, 2.5);
  EXPECT_DOUBLE_EQ(o.rate_hz, 500);
  EXPECT_TRUE(o.rt);
  EXPECT_TRUE(o.json);
  EXPECT_EQ(o.priority, 70);
  EXPECT_EQ(o.cpu, 1);
  EXPECT_TRUE(o.run_cyclictest);
  ASSERT_EQ(parse({"--seconds", "1"}, o, err), ParseOutcome::kRun);
  EXPECT_DOUBLE_EQ(o.rate_hz, 1000);
  EXPECT_FALSE(o.rt);
  EXPECT_EQ(o.cpu, -1);  // the tool picks the first allowed CPU for both runs
  EXPECT_DOUBLE_EQ(o.prepare_lead_us, 0);
  ASSERT_EQ(parse({"--seconds", "1", "--prepare-lead-us", "50"}, o, err), ParseOutcome::kRun) << err;
  EXPECT_DOUBLE_EQ(o.prepare_lead_us, 50);
  EXPECT_EQ(parse({"--help"}, o, err), ParseOutcome::kHelp);
}

TEST(LoopbenchOptions, WorkloadDefaultsToMixedAndTakesEachName) {
  LoopbenchOptions o;
  std::string err;
  ASSERT_EQ(parse({"--seconds", "1"}, o, err), ParseOutcome::kRun);
  EXPECT_EQ(o.workload, Workload::kMixed);
  const std::pair<const char*, Workload> names[] = {{"steady", Workload::kSteady},
                                                    {"setpoints", Workload::kSetPoints},
                                                    {"faults", Workload::kFaults},
                                                    {"mixed", Workload::kMixed}};
  for (const auto& [name, w] : names) {
    ASSERT_EQ(parse({"--seconds", "1", "--workload", name}, o, err), ParseOutcome::kRun) << name;
    EXPECT_EQ(o.workload, w) << name;
  }
}

TEST(LoopbenchOptions, BadArgumentsAreErrorsWithAMessage) {
  const std::vector<std::vector<const char*>> bad = {
      {},
      {"--seconds"},
      {"--seconds", "x"},
      {"--seconds", "0"},
      {"--seconds", "-3"},
      {"--seconds", "nan"},
      {"--seconds", "1e9"},
      {"--seconds", "1", "--rate", "0"},
      {"--seconds", "1", "--rate", "1k"},
      {"--seconds", "1", "--rate"},
      {"--seconds", "1", "--priority", "100"},
      {"--seconds", "1", "--cpu", "-1"},
      {"--seconds", "1", "--bogus"},
      {"--seconds", "0.0001", "--rate", "1"},  // less than one tick
      {"--seconds", "1", "--prepare-lead-us", "-5"},
      {"--seconds", "1", "--prepare-lead-us", "1000"},  // a whole 1 kHz period
      {"--seconds", "1", "--rate", "2000", "--prepare-lead-us", "600"},
      {"--seconds", "1", "--workload"},
      {"--seconds", "1", "--workload", "busy"},
      {"--seconds", "1", "--workload", "Mixed"},
  };
  for (const auto& args : bad) {
    LoopbenchOptions o;
    std::string err;
    EXPECT_EQ(parse(args, o, err), ParseOutcome::kError) << (args.empty() ? "(none)" : args.back());
    EXPECT_FALSE(err.empty());
  }
}

// A cyclictest -h run: 100 samples, one above the histogram.
const char* kSample =
    "# /dev/cpu_dma_latency set to 0us\n"
    "# Histogram\n"
    "000000 000000\n"
    "000005 000050\n"
    "000006 000030\n"
    "000007 000015\n"
    "000008 000000\n"
    "000009 000004\n"
    "# Total: 000000099\n"
    "# Min Latencies: 00005\n"
    "# Avg Latencies: 00008\n"
    "# Max Latencies: 15000\n"
    "# Histogram Overflows: 00001\n"
    "# Histogram Overflow at cycle number:\n"
    "# Thread 0: 00042\n";

TEST(Cyclictest, HistogramPercentilesByNearestRank) {
  CyclictestResult r;
  ASSERT_TRUE(parse_cyclictest_output(kSample, r)) << r.error;
  EXPECT_TRUE(r.ran);
  EXPECT_EQ(r.samples, 100U);
  EXPECT_EQ(r.overflows, 1U);
  EXPECT_DOUBLE_EQ(r.latency.min_us, 5);
  EXPECT_DOUBLE_EQ(r.latency.mean_us, 8);
  EXPECT_DOUBLE_EQ(r.latency.max_us, 15000);
  // Bucket midpoints: cyclictest truncates to whole microseconds.
  EXPECT_DOUBLE_EQ(r.latency.p50_us, 5.5);   // rank 50: the last of the 50 in [5, 6) us
  EXPECT_DOUBLE_EQ(r.latency.p99_us, 9.5);   // rank 99: 50 + 30 + 15 + 4
  EXPECT_DOUBLE_EQ(r.latency.p999_us, 15000);  // rank 100 is the overflow: read as max
}

// The top bucket holds the maximum: its midpoint would read above the maximum
// cyclictest printed, so a percentile there reads as that maximum (order kept).
TEST(Cyclictest, APercentileInTheTopBucketIsTheMaximum) {
  const char* out =
      "# Histogram\n"
      "000004 000090\n"
      "000056 000010\n"
      "# Total: 000000100\n"
      "# Min Latencies: 00004\n"
      "# Avg Latencies: 00009\n"
      "# Max Latencies: 00056\n"
      "# Histogram Overflows: 00000\n";
  CyclictestResult r;
  ASSERT_TRUE(parse_cyclictest_output(out, r)) << r.error;
  EXPECT_DOUBLE_EQ(r.latency.p50_us, 4.5);
  EXPECT_DOUBLE_EQ(r.latency.p99_us, 56);
  EXPECT_DOUBLE_EQ(r.latency.p999_us, 56);
  EXPECT_LE(r.latency.p999_us, r.latency.max_us);
}

TEST(Cyclictest, OutputWithoutHistogramIsAnError) {
  CyclictestResult r;
  EXPECT_FALSE(parse_cyclictest_output("cyclictest: invalid option -- 'n'\nUsage:\n", r));
  EXPECT_FALSE(r.ran);
  EXPECT_FALSE(r.error.empty());
  EXPECT_FALSE(parse_cyclictest_output("", r));
}

TEST(Cyclictest, CommandCarriesTheSettings) {
  CyclictestSettings s;
  s.interval_us = 500;
  s.loops = 2000;
  s.histogram_max_us = 10000;
  EXPECT_EQ(cyclictest_command("/usr/bin/cyclictest", s), "/usr/bin/cyclictest -q -t 1 -i 500 -l 2000 -h 10000");
  s.rt = true;
  s.priority = 70;
  s.cpu = 1;
  EXPECT_EQ(cyclictest_command("cyclictest", s), "cyclictest -q -t 1 -i 500 -l 2000 -h 10000 -m -p 70 -a 1");
}

}  // namespace
}  // namespace boomrt::loopbench
