# Control building blocks: estimator, reference generator, control laws, saturation,
# envelope protection, fault state machine; closed loops on the core forward dynamics.
boomrt_add_gtest(boomrt_control_tests
  SOURCES
    test_joint_estimator.cpp
    test_reference_generator.cpp
    test_replan_search.cpp
    test_control_laws.cpp
    test_envelope_protection.cpp
    test_fault_monitor.cpp
    test_supervision.cpp
  LIBS boomrt::machine_file
  LABELS unit)
boomrt_add_gtest(boomrt_control_loop_tests
  SOURCES
    test_closed_loop.cpp
    test_control_no_alloc.cpp
  LIBS boomrt::machine_file
  LABELS unit slow)  # minutes under ASan at -O0: the debug-asan preset skips label slow

# Not a test: one control tick for instruction counting under callgrind (docs/control.md).
add_executable(boomrt-control-callcount control_callcount.cpp)
target_link_libraries(boomrt-control-callcount PRIVATE boomrt::core boomrt::machine_file)
target_include_directories(boomrt-control-callcount PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(boomrt-control-callcount PRIVATE BOOMRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
boomrt_strict(boomrt-control-callcount)
