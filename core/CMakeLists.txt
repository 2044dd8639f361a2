# core/: pure algorithms. Eigen and <cmath> only: no heap, no exceptions, no RTTI, no OS headers.
# Self-sufficient, so a firmware project can add_subdirectory(core) alone: it brings
# its own warning set and finds Eigen if the parent has not.
#
# Each sub-area is a static library of its own, boomrt::core_<area>, built from every
# .cpp under src/<area>/ (files land in their area without editing this list). An area
# sees only its own headers and those of the areas it links, so the link graph below is
# who may include whom; tests/core checks the headers against it too:
#   dynamics            the boom model and its algorithms
#   truck    -> dynamics
#   control  -> dynamics
#   can                 the wire: codec, E2E, message set
#   ecu      -> dynamics truck control can
# boomrt::core links every area.
if(NOT COMMAND boomrt_strict)
  include(${CMAKE_CURRENT_LIST_DIR}/../cmake/BoomrtWarnings.cmake)
endif()
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

set(BOOMRT_CORE_AREAS dynamics truck control can ecu)
set(BOOMRT_CORE_DEPENDS_dynamics "")
set(BOOMRT_CORE_DEPENDS_truck dynamics)
set(BOOMRT_CORE_DEPENDS_control dynamics)
set(BOOMRT_CORE_DEPENDS_can "")
set(BOOMRT_CORE_DEPENDS_ecu dynamics truck control can)

file(GLOB stray_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(stray_sources)
  message(FATAL_ERROR "core/src: every source belongs to an area folder (${BOOMRT_CORE_AREAS}): ${stray_sources}")
endif()

# The graph, for the include check in tests/core.
set(graph "")
foreach(area ${BOOMRT_CORE_AREAS})
  string(APPEND graph "set(BOOMRT_CORE_DEPENDS_${area} \"${BOOMRT_CORE_DEPENDS_${area}}\")\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/core_area_graph.cmake
     "set(BOOMRT_CORE_AREAS \"${BOOMRT_CORE_AREAS}\")\n${graph}")
set_property(GLOBAL PROPERTY BOOMRT_CORE_AREA_GRAPH ${CMAKE_CURRENT_BINARY_DIR}/core_area_graph.cmake)

set(BOOMRT_CORE_AREA_TARGETS "")
foreach(area ${BOOMRT_CORE_AREAS})
  set(target boomrt_core_${area})
  # An include root holding only this area's headers: boomrt/<area> links to the source folder.
  set(root ${CMAKE_CURRENT_BINARY_DIR}/area_include/${area})
  file(MAKE_DIRECTORY ${root}/boomrt)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/include/boomrt/${area} ${root}/boomrt/${area} SYMBOLIC)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.cpp)
  add_library(${target} STATIC ${sources})
  add_library(boomrt::core_${area} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen)
  foreach(dep ${BOOMRT_CORE_DEPENDS_${area}})
    target_link_libraries(${target} PUBLIC boomrt_core_${dep})
  endforeach()
  target_compile_features(${target} PUBLIC cxx_std_17)
  # Eigen must never reach for the heap behind our back; fixed sizes only.
  target_compile_definitions(${target} PUBLIC EIGEN_MPL2_ONLY EIGEN_DONT_PARALLELIZE)
  target_compile_definitions(${target} PRIVATE EIGEN_NO_IO EIGEN_NO_MALLOC)
  target_compile_options(${target} PRIVATE -fno-exceptions -fno-rtti)
  boomrt_strict(${target})
  list(APPEND BOOMRT_CORE_AREA_TARGETS ${target})
endforeach()
set_property(GLOBAL PROPERTY BOOMRT_CORE_AREA_TARGETS ${BOOMRT_CORE_AREA_TARGETS})

add_library(boomrt_core INTERFACE)
add_library(boomrt::core ALIAS boomrt_core)
target_link_libraries(boomrt_core INTERFACE ${BOOMRT_CORE_AREA_TARGETS})

# Every area's archive: what the bare-metal preset builds and the symbol checks read.
add_custom_target(boomrt_core_archives)
add_dependencies(boomrt_core_archives ${BOOMRT_CORE_AREA_TARGETS})

# Size report (text/data/bss) of core's archives, for the bare-metal figures in the README.
find_program(BOOMRT_SIZE_TOOL NAMES ${CMAKE_SIZE} size)
if(BOOMRT_SIZE_TOOL)
  set(archives "")
  foreach(target ${BOOMRT_CORE_AREA_TARGETS})
    list(APPEND archives $<TARGET_FILE:${target}>)
  endforeach()
  add_custom_target(core-size
    COMMAND ${BOOMRT_SIZE_TOOL} -t ${archives}
    COMMENT "text/data/bss of core/")
  add_dependencies(core-size boomrt_core_archives)
endif()
