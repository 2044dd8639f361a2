# platform/: the Linux ECU runtime (real-time thread, absolute-deadline timer,
# memory locking, signals), the boomrt-ecu executable and the boomrt-loopbench
# timing benchmark. No simulation code.
file(GLOB_RECURSE BOOMRT_PLATFORM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(boomrt_platform STATIC ${BOOMRT_PLATFORM_SOURCES})
add_library(boomrt::platform ALIAS boomrt_platform)
target_include_directories(boomrt_platform PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# The runtime reads no machine file: the executables that do link the loader.
target_link_libraries(boomrt_platform PUBLIC boomrt::hal Threads::Threads)
boomrt_strict(boomrt_platform)

# The process's allocation counter (replaces operator new and malloc): linked by the
# executables and tests that measure allocations, never by a library.
add_library(boomrt_allocation_counter STATIC allocation_counter/allocation_counter.cpp)
add_library(boomrt::allocation_counter ALIAS boomrt_allocation_counter)
target_include_directories(boomrt_allocation_counter PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
boomrt_strict(boomrt_allocation_counter)

# boomrt-loopbench: the loop's timing beside cyclictest. Its pieces (options,
# cyclictest runner, synthetic tick) are a library so that tests reach them; the
# allocation counter goes only into the executable.
add_library(boomrt_loopbench_support STATIC
  loopbench/loopbench_options.cpp
  loopbench/cyclictest_runner.cpp
  loopbench/synthetic_tick.cpp)
target_include_directories(boomrt_loopbench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/loopbench)
target_link_libraries(boomrt_loopbench_support PUBLIC boomrt_platform boomrt::machine_file boomrt::tool_options)
boomrt_strict(boomrt_loopbench_support)

add_executable(boomrt-loopbench loopbench/loopbench_main.cpp)
target_link_libraries(boomrt-loopbench PRIVATE boomrt_loopbench_support boomrt::allocation_counter)
boomrt_tool(boomrt-loopbench)
boomrt_strict(boomrt-loopbench)

# boomrt-cpu-gaps: how often a SCHED_FIFO thread loses its CPU (interrupts, the
# hypervisor): the floor under the loop's compute-time tail.
add_executable(boomrt-cpu-gaps loopbench/cpu_gaps_main.cpp)
target_link_libraries(boomrt-cpu-gaps PRIVATE boomrt_platform boomrt::tool_options)
boomrt_tool(boomrt-cpu-gaps)
boomrt_strict(boomrt-cpu-gaps)

# boomrt-ecu: the ECU executable (platform + hal + machine_file + core; no simulation code).
# The ECU tick (read -> executive_step -> write) is a library so tests drive it
# over the in-process bus.
add_library(boomrt_ecu_tick STATIC ecu/ecu_tick.cpp)
target_include_directories(boomrt_ecu_tick PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ecu)
target_link_libraries(boomrt_ecu_tick PUBLIC boomrt_platform)
boomrt_strict(boomrt_ecu_tick)
add_executable(boomrt-ecu ecu/ecu_main.cpp)
target_link_libraries(boomrt-ecu PRIVATE boomrt_ecu_tick boomrt::machine_file boomrt::tool_options)
boomrt_tool(boomrt-ecu)
boomrt_strict(boomrt-ecu)
