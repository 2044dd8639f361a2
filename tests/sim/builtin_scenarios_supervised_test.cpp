// Both shipped machine files through every built-in scenario with both model-based
// laws: each run settles, or the ECU says why it did not (a FAULT with its cause, or
// the envelope that held the move back) -- never a silent failure in RUN.
#include <string>

#include <gtest/gtest.h>

#include "json_read.hpp"
#include "run_cli.hpp"

namespace {

using boomrt::test::run_cli;
using boomrt::test::unique_temp;
using json = boomrt::test::Json;
using boomrt::test::parse_json;

TEST(BuiltinScenarios, EveryRunSettlesOrReportsWhyNot) {
  for (const char* file : {"f450_boom.toml", "paper_4joint.toml"}) {
    for (const char* scenario : {"paper-sim1", "paper-sim2", "slew-to-side", "tip-over-approach", "unknown-overload",
                                 "slope-5deg"}) {
      for (const char* law : {"pd-gravity", "computed-torque"}) {
        const std::string out = unique_temp(scenario);
        const auto r = run_cli({"sim", "--config", std::string(BOOMRT_SOURCE_DIR) + "/config/" + file, "--scenario",
                                scenario, "--controller", law, "--out", out, "--no-plots", "--json"});
        SCOPED_TRACE(std::string(file) + " " + scenario + " " + law);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const json s = parse_json(r.out);
        const bool settled = !s["settling_time_s"].is_null();
        const bool faulted = s["ecu_final_mode"] == "fault" && s["ecu_fault_code"].get<int>() % 256 != 0;
        // Held back: the envelope limited the move, or the overload refused it.
        const bool held_back = s["ecu_counters"]["envelope_limited_ticks"].get<double>() > 0 ||
                               s["ecu_counters"]["overload_refused_set_points"].get<double>() > 0;
        EXPECT_TRUE(settled || faulted || held_back)
            << "ended " << s["ecu_final_mode"] << " unsettled, no fault, envelope never limited";
        if (s["ecu_final_mode"] == "run") {
          // Running means tracking: no joint far off the operator's path.
          EXPECT_LE(s["max_path_deviation_while_running"].get<double>(), 0.25);
        }
      }
    }
  }
}

}  // namespace
