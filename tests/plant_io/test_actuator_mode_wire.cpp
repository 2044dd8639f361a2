// The actuator mode across the CAN edge: the controller's control::ActuatorMode and the
// plant's sim::ActuatorMode each map to JointCommands' wire value and back, the same
// wire value for the same meaning, and a wire value neither knows is refused.
#include <gtest/gtest.h>

#include <cstdint>

#include "boomrt/ecu/actuator_mode_wire.hpp"
#include "boomrt/sim/actuator_mode_wire.hpp"

namespace boomrt::test {
namespace {

struct ModeRow {
  control::ActuatorMode controller;
  can::CommandMode wire;
  std::uint8_t wire_value;  // docs/can.md, JointCommands byte 1 bits 4-7
  sim::ActuatorMode plant;
};

constexpr ModeRow kRows[] = {
    {control::ActuatorMode::kDisabled, can::CommandMode::kDisabled, 0, sim::ActuatorMode::kDisabled},
    {control::ActuatorMode::kEffort, can::CommandMode::kEffort, 1, sim::ActuatorMode::kEffort},
    {control::ActuatorMode::kHold, can::CommandMode::kHold, 2, sim::ActuatorMode::kHold},
};

TEST(ActuatorModeWire, EachModeHasOneWireValueOnBothSides) {
  for (const ModeRow& r : kRows) {
    EXPECT_EQ(ecu::to_wire(r.controller), r.wire);
    EXPECT_EQ(sim::to_wire(r.plant), r.wire);
    EXPECT_EQ(static_cast<std::uint8_t>(r.wire), r.wire_value);
    control::ActuatorMode controller = control::ActuatorMode::kDisabled;
    sim::ActuatorMode plant = sim::ActuatorMode::kDisabled;
    ASSERT_TRUE(ecu::from_wire(r.wire, controller));
    ASSERT_TRUE(sim::from_wire(r.wire, plant));
    EXPECT_EQ(controller, r.controller);
    EXPECT_EQ(plant, r.plant);
  }
}

TEST(ActuatorModeWire, UnknownWireValuesAreRefusedAndLeaveTheModeAsItWas) {
  for (std::uint8_t raw : {std::uint8_t{3}, std::uint8_t{15}, std::uint8_t{255}}) {
    const auto wire = static_cast<can::CommandMode>(raw);
    control::ActuatorMode controller = control::ActuatorMode::kHold;
    sim::ActuatorMode plant = sim::ActuatorMode::kHold;
    EXPECT_FALSE(ecu::from_wire(wire, controller)) << int{raw};
    EXPECT_FALSE(sim::from_wire(wire, plant)) << int{raw};
    EXPECT_EQ(controller, control::ActuatorMode::kHold);
    EXPECT_EQ(plant, sim::ActuatorMode::kHold);
  }
}

TEST(ActuatorModeWire, AModeOutsideItsEnumGoesOutDisabled) {
  EXPECT_EQ(ecu::to_wire(static_cast<control::ActuatorMode>(9)), can::CommandMode::kDisabled);
  EXPECT_EQ(sim::to_wire(static_cast<sim::ActuatorMode>(9)), can::CommandMode::kDisabled);
}

}  // namespace
}  // namespace boomrt::test
