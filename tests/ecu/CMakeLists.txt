# The per-tick executive closed around a forward-dynamics plant.
boomrt_add_gtest(boomrt_executive_test SOURCES executive_test.cpp LIBS boomrt::config LABELS unit)
