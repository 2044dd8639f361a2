#include "boomrt/machine_file/default_machine_file.hpp"

#include "boomrt/machine_file/machine_config.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>

// The data directory relative to the executables' directory (GNUInstallDirs' bindir
// to datadir/boomrt/config), set by the build.
#ifndef BOOMRT_CONFIG_DIR_FROM_BINDIR
#define BOOMRT_CONFIG_DIR_FROM_BINDIR "../share/boomrt/config"
#endif

namespace boomrt::config {
namespace {

// The running executable's directory, "" if the kernel will not say.
std::string executable_dir() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  std::string exe(buf, static_cast<std::size_t>(n));
  const std::size_t slash = exe.rfind('/');
  return slash == std::string::npos ? std::string{} : exe.substr(0, slash);
}

}  // namespace

std::string default_machine_file_path() {
  const std::string config_dir = BOOMRT_CONFIG_DIR_FROM_BINDIR;
  if (!config_dir.empty() && config_dir.front() == '/') return config_dir + "/" + kDefaultMachineFileName;
  const std::string dir = executable_dir();
  if (dir.empty()) return {};
  return dir + "/" + config_dir + "/" + kDefaultMachineFileName;
}

bool find_default_machine_file(std::string& path, ConfigError& err) {
  path = default_machine_file_path();
  struct stat st {};
  if (!path.empty() && stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return true;
  err = ConfigError{};
  err.file = path.empty() ? std::string("(default machine file)") : path;
  err.message = path.empty() ? "cannot locate the running executable to find the default machine file; "
                               "give one with --config FILE"
                             : "no default machine file here (looked beside the executable, where an "
                               "install or build tree keeps share/boomrt/config); give one with --config FILE";
  return false;
}

bool machine_file_and_joint_count(std::string& path, int& joints, ConfigError& err) {
  if (path.empty() && !find_default_machine_file(path, err)) return false;
  return read_joint_count(path, joints, err);
}

}  // namespace boomrt::config
