#include "cyclictest_runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

namespace boomrt::loopbench {

std::string find_cyclictest() {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  std::stringstream ss(dirs);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/cyclictest";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string cyclictest_command(const std::string& executable, const CyclictestSettings& s) {
  std::string cmd = executable + " -q -t 1";  // the caller quotes the path for the shell
  cmd += " -i " + std::to_string(s.interval_us);
  cmd += " -l " + std::to_string(s.loops);
  cmd += " -h " + std::to_string(s.histogram_max_us);
  if (s.rt) cmd += " -m -p " + std::to_string(s.priority);
  if (s.cpu >= 0) cmd += " -a " + std::to_string(s.cpu);
  return cmd;
}

namespace {
bool summary_value(const std::string& line, const char* key, std::uint64_t& out) {
  const std::size_t n = std::strlen(key);
  if (line.compare(0, n, key) != 0) return false;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(line.c_str() + n, &end, 10);
  if (end == line.c_str() + n) return false;
  out = v;
  return true;
}
}  // namespace

bool parse_cyclictest_output(const std::string& text, CyclictestResult& out) {
  std::vector<std::uint64_t> hist;  // hist[us] = count
  std::uint64_t total = 0, overflows = 0, min_us = 0, avg_us = 0, max_us = 0;
  bool have_total = false, have_min = false, have_avg = false, have_max = false, have_overflows = false;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      have_total |= summary_value(line, "# Total:", total);
      have_min |= summary_value(line, "# Min Latencies:", min_us);
      have_avg |= summary_value(line, "# Avg Latencies:", avg_us);
      have_max |= summary_value(line, "# Max Latencies:", max_us);
      have_overflows |= summary_value(line, "# Histogram Overflows:", overflows);
      continue;
    }
    unsigned long long bucket = 0, count = 0;
    char extra = 0;
    if (std::sscanf(line.c_str(), "%llu %llu %c", &bucket, &count, &extra) == 2 && bucket < 10'000'000ULL) {
      const auto b = static_cast<std::size_t>(bucket);  // < 1e7: fits every size_t
      if (hist.size() <= b) hist.resize(b + 1, 0);
      hist[b] = count;
    }
  }
  if (hist.empty() || !have_total || !have_min || !have_avg || !have_max) {
    out.ran = false;
    out.error = "cyclictest printed no histogram summary";
    return false;
  }
  if (!have_overflows) overflows = 0;
  out.samples = total + overflows;
  out.overflows = overflows;
  out.latency.count = out.samples;
  out.latency.min_us = static_cast<double>(min_us);
  out.latency.mean_us = static_cast<double>(avg_us);
  out.latency.max_us = static_cast<double>(max_us);
  // Nearest-rank percentiles over every sample; a rank among the overflows reads as max.
  // cyclictest truncates each latency to whole microseconds (bucket b holds [b, b+1)),
  // so a percentile is its bucket's midpoint, b + 0.5 -- as boomrt's own percentiles
  // are bin midpoints; reading b would put cyclictest 0.5 us low on average.
  auto percentile = [&](double fraction) {
    if (out.samples == 0) return 0.0;
    std::uint64_t rank = static_cast<std::uint64_t>(std::ceil(fraction * static_cast<double>(out.samples)));
    if (rank < 1) rank = 1;
    std::uint64_t seen = 0;
    for (std::size_t us = 0; us < hist.size(); ++us) {
      seen += hist[us];
      // Never past the maximum cyclictest printed (also whole microseconds): a rank
      // in the top bucket reads as that maximum, so min <= p50 <= ... <= max holds.
      if (seen >= rank) return std::fmin(static_cast<double>(us) + 0.5, static_cast<double>(max_us));
    }
    return static_cast<double>(max_us);
  };
  out.latency.p50_us = percentile(0.50);
  out.latency.p99_us = percentile(0.99);
  out.latency.p999_us = percentile(0.999);
  out.ran = true;
  out.error.clear();
  return true;
}

CyclictestResult run_cyclictest(const CyclictestSettings& s) {
  CyclictestResult result;
  const std::string exe = find_cyclictest();
  if (exe.empty()) {
    result.error = "cyclictest not installed (Debian package rt-tests)";
    return result;
  }
  if (exe.find('\'') != std::string::npos) {
    result.error = "cyclictest path contains a quote: " + exe;
    return result;
  }
  result.command = cyclictest_command(exe, s);
  // The command holds only the found path (single-quoted) and numbers; stderr joins
  // stdout so that a failure's message can be shown.
  const std::string shell = "'" + exe + "'" + result.command.substr(exe.size()) + " 2>&1";
  FILE* pipe = ::popen(shell.c_str(), "r");
  if (pipe == nullptr) {
    result.error = std::string("cannot start cyclictest: ") + std::strerror(errno);
    return result;
  }
  std::string text;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof(buf), pipe)) > 0) text.append(buf, n);
  const int status = ::pclose(pipe);
  const std::string command = result.command;
  if (!parse_cyclictest_output(text, result)) {
    const std::size_t cut = text.find('\n');
    result.error = "cyclictest failed (status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                   "): " + (cut == std::string::npos ? text : text.substr(0, cut));
  }
  result.command = command;
  return result;
}

}  // namespace boomrt::loopbench
