# Unit tests of the CAN HAL: in-process bus, filters, clocks, and the SocketCAN
# backend's paths that need no CAN in the kernel (name checks, missing interface).
boomrt_add_gtest(boomrt_hal_tests
  SOURCES test_clock.cpp test_can_filter.cpp test_frame_sink.cpp test_error_frame.cpp
          test_in_process_bus.cpp test_socketcan_no_kernel.cpp
          test_message_filters.cpp
  LIBS boomrt::hal
  LABELS unit)

# HAL benchmarks, a binary of their own until boomrt-bench links boomrt::hal
# (then bench_hal.cpp moves to tests/bench/ unchanged).
find_package(benchmark QUIET)
if(BOOMRT_BUILD_BENCH AND benchmark_FOUND)
  add_executable(boomrt-hal-bench bench_hal.cpp)
  target_link_libraries(boomrt-hal-bench PRIVATE boomrt::hal benchmark::benchmark benchmark::benchmark_main)
  boomrt_strict(boomrt-hal-bench)
endif()
