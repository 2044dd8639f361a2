# Truck: 7-DOF ride model, quasi-static wheel loads, stability measures.
boomrt_add_gtest(boomrt_truck_tests
  SOURCES test_truck_params.cpp test_quasi_static.cpp test_truck_dynamics.cpp
          test_stability.cpp test_force_angle.cpp test_truck_boom.cpp
  LIBS boomrt::machine_file
  LABELS unit)
# The A92.2 check sweeps ~110,000 boom poses: under a Debug sanitizer build that
# takes minutes, so the debug-asan preset skips it (label slow).
boomrt_add_gtest(boomrt_truck_a92_tests
  SOURCES test_truck_a92.cpp
  LIBS boomrt::machine_file
  LABELS unit slow)
# The stability-optimal tip shape on the shipped machine (loaded by the machine-file loader).
boomrt_add_gtest(boomrt_stable_tip_shape_test SOURCES stable_tip_shape_test.cpp LIBS boomrt::machine_file LABELS unit)
