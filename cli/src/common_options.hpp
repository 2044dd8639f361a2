#pragma once
// The option lines the subcommands share, so each is written (and worded) once.
#include <initializer_list>
#include <vector>

#include "cli_args.hpp"
#include "machine_file_arg.hpp"

namespace boomrt::cli {

inline const OptionSpec kConfigOption{"config", true, kConfigOptionHelp};
inline const OptionSpec kJointPositionsOption{
    "q", true, "joint positions v1,...,vN [rad, m for prismatic joints], |q| <= 1e4 (required)"};
inline const OptionSpec kJointVelocitiesOption{"qd", true,
                                               "joint velocities v1,...,vN, |qd| <= 1e3 (default: all zero)"};
inline const OptionSpec kJointAccelerationsOption{"qdd", true,
                                                  "joint accelerations v1,...,vN, |qdd| <= 1e5 (default: all zero)"};
inline const OptionSpec kPayloadOption{"payload", true,
                                       "platform payload [kg], 0 to 1e5, instead of the file's [boom.payload] mass"};
inline const OptionSpec kSlopeRollOption{
    "slope-roll", true, "truck roll relative to level [rad], |roll| <= pi/2, ISO 8855 (left side up > 0; default 0)"};
inline const OptionSpec kSlopePitchOption{
    "slope-pitch", true, "truck pitch relative to level [rad], |pitch| <= pi/2, ISO 8855 (nose down > 0; default 0)"};
inline const OptionSpec kJsonOption{"json", false, "print one JSON object instead of a table"};
inline const OptionSpec kAllowOutOfLimitsOption{"allow-out-of-limits", false,
                                                "warn instead of failing when q is outside the joint limits"};
inline const OptionSpec kHelpOption{"help", false, "show this help"};

// The options of a subcommand evaluating one boom state: the machine file, q, qd, qdd,
// then `more`, then --json, --allow-out-of-limits and --help.
inline std::vector<OptionSpec> joint_state_options(std::initializer_list<OptionSpec> more) {
  std::vector<OptionSpec> all = {kConfigOption, kJointPositionsOption, kJointVelocitiesOption,
                                 kJointAccelerationsOption};
  all.insert(all.end(), more.begin(), more.end());
  all.insert(all.end(), {kJsonOption, kAllowOutOfLimitsOption, kHelpOption});
  return all;
}

}  // namespace boomrt::cli
