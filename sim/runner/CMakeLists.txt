# sim/runner/: one closed-loop simulation run and its parts -- the loop (plant, boom
# node, operator and, in lockstep, the ECU on one bus), the recorder (run.csv, the bus
# capture), the statistics and summary.json, the plots -- the scenarios and scenario
# files it runs, and settling metrics. Includes no CLI header; the boomrt tool (cli/)
# links it.
boomrt_sim_library(sim_runner
  LINKS boomrt::core boomrt::hal boomrt::machine_file boomrt::plant boomrt::plant_io)
target_link_libraries(boomrt_sim_runner PRIVATE PkgConfig::TOMLPP)
