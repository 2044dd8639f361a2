# platform/: the Linux ECU runtime (real-time thread, absolute-deadline timer,
# memory locking, signals), the boomrt-ecu executable and the boomrt-loopbench
# timing benchmark. No simulation code.
file(GLOB_RECURSE BOOMRT_PLATFORM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(boomrt_platform STATIC ${BOOMRT_PLATFORM_SOURCES})
add_library(boomrt::platform ALIAS boomrt_platform)
target_include_directories(boomrt_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(boomrt_platform PUBLIC boomrt::hal boomrt::config Threads::Threads)
boomrt_strict(boomrt_platform)
