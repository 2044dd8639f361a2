# Plant: the boom coupled to the 7-DOF truck, its integrators and its physics checks.
set(plant_includes ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/truck)
boomrt_add_gtest(boomrt_plant_tests
  SOURCES test_plant_physics.cpp test_plant_integrators.cpp
  LIBS boomrt::plant boomrt::machine_file
  # slow: long integrations (Dormand-Prince at 1e-12, 30 s settling runs) take minutes
  # under the sanitizers and qemu-user; the host ctest stage runs them (and they were run
  # clean under ASan+UBSan when written).
  LABELS unit slow)
target_include_directories(boomrt_plant_tests PRIVATE ${plant_includes})

# Cost per advance(): a Google Benchmark, built with -DBOOMRT_BUILD_BENCH=ON.
find_package(benchmark QUIET)
if(BOOMRT_BUILD_BENCH AND benchmark_FOUND)
  add_executable(boomrt-plant-bench bench_plant.cpp)
  target_include_directories(boomrt-plant-bench PRIVATE ${plant_includes})
  target_link_libraries(boomrt-plant-bench PRIVATE boomrt::plant boomrt::machine_file GTest::gtest benchmark::benchmark)
  target_include_directories(boomrt-plant-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(boomrt-plant-bench PRIVATE BOOMRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  boomrt_strict(boomrt-plant-bench)
endif()
