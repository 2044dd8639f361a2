# hal/: narrow device interfaces (CAN bus, clock) and their backends, plus the
# host-side loaders (configuration files) that platform/ and sim/ both use.
# Sources are picked up by folder so that areas add files without editing this list.
file(GLOB_RECURSE BOOMRT_HAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/hal/*.cpp)
file(GLOB_RECURSE BOOMRT_CONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/config/*.cpp)

if(BOOMRT_HAL_SOURCES)
  add_library(boomrt_hal STATIC ${BOOMRT_HAL_SOURCES})
  target_include_directories(boomrt_hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(boomrt_hal PUBLIC boomrt::core Threads::Threads)
  boomrt_strict(boomrt_hal)
else()
  add_library(boomrt_hal INTERFACE)
  target_include_directories(boomrt_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(boomrt_hal INTERFACE boomrt::core)
endif()
add_library(boomrt::hal ALIAS boomrt_hal)

# Configuration loading (TOML): outside core/, so core never sees a parser.
if(BOOMRT_CONFIG_SOURCES)
  add_library(boomrt_config STATIC ${BOOMRT_CONFIG_SOURCES})
  add_library(boomrt::config ALIAS boomrt_config)
  target_include_directories(boomrt_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(boomrt_config PUBLIC boomrt::core PRIVATE PkgConfig::TOMLPP)
  boomrt_strict(boomrt_config)
endif()
