# sim/: the desktop plant, scenarios and the `boomrt` command-line tool.
file(GLOB BOOMRT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(BOOMRT_CLI_SOURCES)
  add_executable(boomrt ${BOOMRT_CLI_SOURCES})
  target_include_directories(boomrt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(boomrt PRIVATE boomrt::core boomrt::hal boomrt::config)
  target_compile_definitions(boomrt PRIVATE BOOMRT_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/f450_boom.toml")
  boomrt_strict(boomrt)
endif()
