# sim/plant_io/: the boom hardware's side of the bus. Encoder models (quantisation,
# seeded noise, latency), the boom's CAN node (JointPositions and BoomHeartbeat out,
# JointCommands and ECU telemetry in) and the fault windows it injects. Desktop code,
# but fixed sizes and no heap on the per-period path, like the node it stands for.
file(GLOB BOOMRT_PLANT_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(boomrt_plant_io STATIC ${BOOMRT_PLANT_IO_SOURCES})
add_library(boomrt::plant_io ALIAS boomrt_plant_io)
target_include_directories(boomrt_plant_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(boomrt_plant_io PUBLIC boomrt::core boomrt::plant)  # the plant's ActuatorCommand
boomrt_strict(boomrt_plant_io)
