// Where the tools look for their machine file when given none: beside the executable,
// as installed (<bindir>/../share/boomrt/config) or as the build tree mirrors it, never
// in the sources; and what `--version` prints.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "boomrt/version.hpp"
#include "run_cli.hpp"

namespace boomrt::test {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kPose = {"dynamics", "--q", "0,0.261799,0,0,0"};

// A fresh prefix holding a copy of the built boomrt at bin/boomrt, as an install
// would place it; the path as the kernel reports it (canonical).
fs::path prefix_with_tool(const std::string& name) {
  const fs::path root = unique_temp(name);
  fs::remove_all(root);
  fs::create_directories(root / "bin");
  fs::copy_file(BOOMRT_CLI, root / "bin" / "boomrt");
  return fs::canonical(root);
}

TEST(DefaultMachineFile, BuiltToolReadsTheBuildTreesCopy) {
  const CliResult r = run_cli(kPose);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("share/boomrt/config/f450_boom.toml"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(BOOMRT_SOURCE_DIR "/config/"), std::string::npos) << r.out;
}

TEST(DefaultMachineFile, ToolWithoutItsDataNamesThePathTriedAndExitsTwo) {
  const fs::path root = prefix_with_tool("bare_prefix");
  const CliResult r = run_tool((root / "bin" / "boomrt").string(), kPose);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find((root / "bin" / ".." / "share" / "boomrt" / "config" / "f450_boom.toml").string()),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--config FILE"), std::string::npos) << r.err;
  fs::remove_all(root);
}

TEST(DefaultMachineFile, ToolMovedWithItsDataDirectoryReadsThatCopy) {
  const fs::path root = prefix_with_tool("moved_prefix");
  fs::create_directories(root / "share" / "boomrt" / "config");
  fs::copy_file(BOOMRT_SOURCE_DIR "/config/f450_boom.toml", root / "share" / "boomrt" / "config" / "f450_boom.toml");
  const CliResult r = run_tool((root / "bin" / "boomrt").string(), kPose);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(root.string()), std::string::npos) << r.out;
  fs::remove_all(root);
}

TEST(ToolVersion, PrintsTheToolNameAndTheProjectVersion) {
  const CliResult r = run_cli({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("boomrt ") + BOOMRT_VERSION_STRING + "\n");
  EXPECT_EQ(std::string(BOOMRT_VERSION_STRING).rfind(BOOMRT_VERSION, 0), 0u) << BOOMRT_VERSION_STRING;
}

}  // namespace
}  // namespace boomrt::test
