# The boom hardware's side of the bus: encoder models and the boom's CAN node with
# its fault injection, checked against core's own ECU-side receivers.
if(TARGET boomrt::plant_io)
  boomrt_add_gtest(test_plant_io_sensors
    SOURCES test_joint_sensors.cpp
    LIBS boomrt::plant_io)
  boomrt_add_gtest(test_plant_io_node
    SOURCES test_boom_can_node.cpp
    LIBS boomrt::plant_io)
  boomrt_add_gtest(test_plant_io_tilt
    SOURCES test_tilt_sensor_node.cpp
    LIBS boomrt::plant_io)
  boomrt_add_gtest(test_plant_io_actuator_mode_wire
    SOURCES test_actuator_mode_wire.cpp
    LIBS boomrt::plant_io)
endif()
# Against core's whole EcuNode; the machine from config/f450_boom.toml.
if(TARGET boomrt::plant_io AND TARGET boomrt::machine_file)
  boomrt_add_gtest(test_plant_io_with_ecu
    SOURCES test_boom_node_with_ecu.cpp
    LIBS boomrt::plant_io boomrt::machine_file)
endif()
# The effort sensors and the boom node's JointEfforts, decoded by core's dispatcher.
if(TARGET boomrt::plant_io)
  boomrt_add_gtest(test_plant_io_efforts
    SOURCES test_effort_sensors.cpp
    LIBS boomrt::plant_io)
endif()
