# sim/: the desktop simulator: plant, the boom hardware's side of the bus and the
# scenario runner. The `boomrt` command-line tool that drives it is cli/.
#   plant/     boom forward dynamics coupled to the 7-DOF truck, integrators
#   plant_io/  the boom hardware's side of the bus: encoders, CAN node, fault injection
#   runner/    closed-loop scenario runs: scenarios and scenario files, the run loop,
#              run logs, plots and settling metrics (boomrt sim)
# One library of the simulator, boomrt_NAME (boomrt::NAME): the calling folder's
# src/*.cpp, its include/ for whoever links it, LINKS public, the house warnings.
function(boomrt_sim_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINKS")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(boomrt_${name} STATIC ${sources})
  add_library(boomrt::${name} ALIAS boomrt_${name})
  target_include_directories(boomrt_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(boomrt_${name} PUBLIC ${arg_LINKS})
  boomrt_strict(boomrt_${name})
endfunction()

foreach(part plant plant_io runner)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
