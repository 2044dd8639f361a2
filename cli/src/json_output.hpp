#pragma once
// A subcommand's --json document: the inputs it echoes, and printing it as one line
// on stdout, or, when a result is not a finite number, nothing on stdout and one
// line on stderr naming it.
#include <cstdio>
#include <string>

#include "boomrt/sim/json_writer.hpp"
#include "cli_args.hpp"

namespace boomrt::cli {

// The inputs loads and envelope both echo: the machine file, the pose under `pose_key`,
// the payload and the slope.
template <typename Pose>
void write_inputs(JsonWriter& j, const std::string& path, const char* pose_key, const Pose& q, double payload_kg,
                  double roll, double pitch) {
  j.key("config").value(path);
  j.key(pose_key).numbers(q);
  j.key("payload_kg").value(payload_kg);
  j.key("slope_roll_rad").value(roll);
  j.key("slope_pitch_rad").value(pitch);
}

inline int print_json(const char* command, const JsonWriter& j) {
  std::string text, error;
  if (!j.finish(text, error)) {
    std::fprintf(stderr, "boomrt %s: result %s; nothing printed\n", command, error.c_str());
    return kUsageExitCode;
  }
  std::printf("%s\n", text.c_str());
  return 0;
}

}  // namespace boomrt::cli
