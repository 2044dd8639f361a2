# sim/plant_io/: the boom hardware's side of the bus. Encoder models (quantisation,
# seeded noise, latency), the boom's CAN node (JointPositions and BoomHeartbeat out,
# JointCommands and ECU telemetry in) and the fault windows it injects. Desktop code,
# but fixed sizes and no heap on the per-period path, like the node it stands for.
boomrt_sim_library(plant_io LINKS boomrt::core)
