# sim/runner/: one closed-loop simulation run (plant, boom node and, in lockstep,
# the ECU on one bus), the scenarios and scenario files it runs, and what it writes
# (run log, JSON summary, plots, settling metrics). Includes no CLI header; the
# boomrt tool (cli/) links it.
file(GLOB BOOMRT_SIM_RUNNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(boomrt_sim_runner STATIC ${BOOMRT_SIM_RUNNER_SOURCES})
add_library(boomrt::sim_runner ALIAS boomrt_sim_runner)
target_include_directories(boomrt_sim_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(boomrt_sim_runner
  PUBLIC boomrt::core boomrt::hal boomrt::machine_file boomrt::plant boomrt::plant_io nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::TOMLPP)
boomrt_strict(boomrt_sim_runner)
