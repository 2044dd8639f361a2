# platform/: the periodic loop on a fake clock, histograms, signals, no allocation
# in the hot path, and the two executables run as a user runs them.
if(NOT TARGET boomrt_platform)
  return()
endif()

boomrt_add_gtest(boomrt_platform_test
  SOURCES test_deadline_schedule.cpp test_periodic_loop.cpp test_duration_histogram.cpp
          test_shutdown_signal.cpp test_loop_no_alloc.cpp test_loopbench_parts.cpp test_ecu_tick.cpp
          test_realtime_setup.cpp
  LIBS boomrt_loopbench_support boomrt_ecu_tick boomrt::machine_file
  LABELS unit)

boomrt_add_gtest(boomrt_platform_tools_test SOURCES test_platform_tools.cpp LIBS boomrt::version LABELS unit)
target_compile_definitions(boomrt_platform_tools_test PRIVATE
  BOOMRT_LOOPBENCH_EXE="$<TARGET_FILE:boomrt-loopbench>"
  BOOMRT_ECU_EXE="$<TARGET_FILE:boomrt-ecu>"
  BOOMRT_CPU_GAPS_EXE="$<TARGET_FILE:boomrt-cpu-gaps>")
add_dependencies(boomrt_platform_tools_test boomrt-loopbench boomrt-ecu boomrt-cpu-gaps)
