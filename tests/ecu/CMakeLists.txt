# The per-tick executive closed around a forward-dynamics plant.
boomrt_add_gtest(boomrt_executive_test SOURCES executive_test.cpp LIBS boomrt::machine_file LABELS unit)
# The ECU node (CAN side around the executive) closed around the same plant, frames only.
boomrt_add_gtest(boomrt_ecu_node_test SOURCES ecu_node_test.cpp LIBS boomrt::machine_file LABELS unit)
# The tip move (search, path, waypoints) against an ideal executive.
boomrt_add_gtest(boomrt_tip_move_test SOURCES tip_move_test.cpp LIBS boomrt::machine_file LABELS unit)
