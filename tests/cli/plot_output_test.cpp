// The tools' gnuplot output as a user meets it: stdout stays the --json channel
// while plotting, paths with spaces and quotes work, Ctrl-C while gnuplot draws
// exits 130 and says so, and a run into a used --out folder starts by removing what
// an earlier run left there.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace boomrt::test {
namespace {

const std::string kConfig = std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml";

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// A folder whose name needs quoting in a shell and in gnuplot.
std::string awkward_folder() {
  const std::string dir = unique_temp("it's a \"plot\" dir");
  std::filesystem::create_directories(dir);
  return dir;
}

// `s` single-quoted for sh.
std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

TEST(PlotOutput, EnvelopePlotIntoAQuotedPathKeepsStdoutOneJsonDocument) {
  if (!have_gnuplot()) FAIL() << "gnuplot (Debian gnuplot-nox, scripts/deps/host.txt) is required";
  const std::string png = awkward_folder() + "/envelope plot.png";
  const CliResult r = run_cli({"envelope", "--config", kConfig, "--step-deg", "30", "--json", "--plot", png});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "one line: " << r.out;
  EXPECT_EQ(read_file(png).substr(1, 3), "PNG");
  EXPECT_FALSE(std::filesystem::exists(png + ".tmp"));
}

TEST(PlotOutput, SimPlotsIntoAQuotedFolderAndJsonStaysClean) {
  if (!have_gnuplot()) FAIL() << "gnuplot (Debian gnuplot-nox, scripts/deps/host.txt) is required";
  const std::string out = awkward_folder();
  const CliResult r = run_cli({"sim", "--scenario", "paper-sim2", "--duration", "0.2", "--json", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
  EXPECT_EQ(read_file(out + "/joint_angles.png").substr(1, 3), "PNG");
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  }
}

TEST(PlotOutput, CtrlCWhileGnuplotDrawsExits130AndLeavesNoPlot) {
  // A stand-in gnuplot that says it started and then draws forever: the signal
  // lands while plotting, whatever the machine's speed.
  const std::string dir = awkward_folder();
  const std::string bin = dir + "/bin";
  const std::string marker = dir + "/gnuplot started";
  std::filesystem::create_directories(bin);
  std::ofstream(bin + "/gnuplot") << "#!/bin/sh\ntouch " << shell_quoted(marker) << "\nexec sleep 60\n";
  std::filesystem::permissions(bin + "/gnuplot", std::filesystem::perms::owner_all);
  const std::string png = dir + "/envelope.png";
  const std::string err = dir + "/stderr.txt";
  const std::string script =
      "PATH=" + shell_quoted(bin) + ":\"$PATH\" " + std::string(BOOMRT_CLI_LAUNCHER) + shell_quoted(BOOMRT_CLI) +
      " envelope --config " + shell_quoted(kConfig) + " --step-deg 30 --plot " + shell_quoted(png) + " >/dev/null 2>" +
      shell_quoted(err) + " & pid=$!; n=0; while [ ! -e " + shell_quoted(marker) +
      " ] && [ $n -lt 6000 ]; do sleep 0.01; n=$((n+1)); done; kill -INT $pid; wait $pid; exit $?";
  const int status = std::system(("sh -c " + shell_quoted(script)).c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << read_file(err);
  EXPECT_NE(read_file(err).find("interrupted by signal 2 while plotting"), std::string::npos) << read_file(err);
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_FALSE(std::filesystem::exists(png + ".tmp"));
}

TEST(PlotOutput, ARunRemovesTheStaleFilesOfAnEarlierRunInItsFolder) {
  const std::string out = awkward_folder();
  for (const char* name : {"run.csv.tmp", "plots.gp.tmp", "joint_angles.png", "stability.png"}) {
    std::ofstream(out + "/" + name) << "left by an interrupted run";
  }
  std::ofstream(out + "/notes.txt") << "the user's";
  const CliResult r = run_cli({"sim", "--scenario", "paper-sim2", "--duration", "0.2", "--no-plots", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"run.csv.tmp", "plots.gp.tmp", "joint_angles.png", "stability.png"}) {
    EXPECT_FALSE(std::filesystem::exists(out + "/" + name)) << name;
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/notes.txt"));
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.json"));
}

}  // namespace
}  // namespace boomrt::test
