# hal/: narrow device interfaces (CAN bus, clock) and their backends: devices and
# clocks only (the machine-file loader is machine_file/).
# Sources are picked up by folder so that areas add files without editing this list.
file(GLOB_RECURSE BOOMRT_HAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/hal/*.cpp)

if(BOOMRT_HAL_SOURCES)
  add_library(boomrt_hal STATIC ${BOOMRT_HAL_SOURCES})
  target_include_directories(boomrt_hal PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(boomrt_hal PUBLIC boomrt::core Threads::Threads)
  boomrt_strict(boomrt_hal)
else()
  add_library(boomrt_hal INTERFACE)
  target_include_directories(boomrt_hal INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(boomrt_hal INTERFACE boomrt::core)
endif()
add_library(boomrt::hal ALIAS boomrt_hal)

