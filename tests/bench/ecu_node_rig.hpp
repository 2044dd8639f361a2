#pragma once
// The default machine's EcuNode set up as boomrt-ecu sets it up (the executive's
// configuration from the machine file, its tilt sensor), and the tilt sensor's SSI2
// frame for a slope: the set-up the ECU-node benchmarks share. Aborts on a broken
// machine file (a benchmark set-up, not a test).
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "boomrt/ecu/ecu_node.hpp"
#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/machine_file/tilt_sensor_config.hpp"
#include "default_machine.hpp"

namespace boomrt::bench {

struct EcuNodeRig {
  static constexpr int kJoints = 5;
  using Node = ecu::EcuNode<double, kJoints>;
  static constexpr std::uint64_t kPeriodUs = 1000;
  static constexpr std::uint64_t kTiltEveryTicks = can::kSsi2Period_us / kPeriodUs;

  // slope_rad: the truck's roll and SAE J670 pitch the SSI2 frame reports (the truck's
  // ISO 8855 pitch is its negative). hold_until_weighed: the machine file's if unset.
  EcuNodeRig(const char* who, double slope_rad, std::optional<bool> hold_until_weighed = std::nullopt) {
    config::MachineConfig<kJoints> cfg;
    load_default_machine(cfg, model, truck, who);
    config = config::executive_config_from(cfg, model, 1e-6 * static_cast<double>(kPeriodUs));
    if (hold_until_weighed) config.payload.hold_until_weighed = *hold_until_weighed;
    const ecu::TiltSensorSetup tilt = config::tilt_sensor_setup_from(cfg.tilt);
    if (!node.set_tilt_sensor(tilt)) std::abort();
    if (node.configure(model, truck, config, addressing, 0) != ecu::ExecutiveConfigError::kOk) std::abort();
    can::SlopeSensor2 attitude;
    attitude.roll_rad = slope_rad;
    attitude.pitch_rad = slope_rad;
    attitude.roll_figure_of_merit = can::FigureOfMerit::kFullyFunctional;
    attitude.pitch_figure_of_merit = can::FigureOfMerit::kFullyFunctional;
    if (can::encode_ssi2(attitude, tilt.receiver.source_address, can::kSsi2DefaultPriority, tilt_frame) !=
        can::EncodeStatus::kOk) {
      std::abort();
    }
  }

  Model<double, kJoints> model{};
  truck::TruckModel<double> truck{};
  ecu::ExecutiveConfig<double, kJoints> config{};
  can::CanAddressing addressing{};
  Node node{};
  Node::TxFrames tx{};
  can::Frame tilt_frame{};
};

}  // namespace boomrt::bench
