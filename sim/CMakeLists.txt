# sim/: the desktop plant, scenarios and the `boomrt` command-line tool.
#   plant/     boom forward dynamics coupled to the 7-DOF truck, integrators
#   plant_io/  the boom hardware's side of the bus: encoders, CAN node, fault injection
#   src/       the `boomrt` CLI: dynamics, loads, envelope, sim (scenario runner)
foreach(part plant plant_io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

file(GLOB BOOMRT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(BOOMRT_CLI_SOURCES)
  add_executable(boomrt ${BOOMRT_CLI_SOURCES})
  target_include_directories(boomrt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(boomrt PRIVATE boomrt::core boomrt::hal boomrt::config PkgConfig::TOMLPP)
  foreach(lib plant plant_io)
    if(TARGET boomrt::${lib})
      target_link_libraries(boomrt PRIVATE boomrt::${lib})
    endif()
  endforeach()
  target_compile_definitions(boomrt PRIVATE BOOMRT_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/f450_boom.toml")
  boomrt_strict(boomrt)
endif()
