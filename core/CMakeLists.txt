# core/: pure algorithms. Eigen and <cmath> only: no heap, no exceptions, no RTTI, no OS headers.
# Every .cpp under core/src is part of the library (explicit template instantiations and
# the few non-template pieces); areas add files without editing this list.
# Self-sufficient, so a firmware project can add_subdirectory(core) alone: it brings
# its own warning set and finds Eigen if the parent has not.
if(NOT COMMAND boomrt_strict)
  include(${CMAKE_CURRENT_LIST_DIR}/../cmake/BoomrtWarnings.cmake)
endif()
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

file(GLOB_RECURSE BOOMRT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

add_library(boomrt_core STATIC ${BOOMRT_CORE_SOURCES})
add_library(boomrt::core ALIAS boomrt_core)
target_include_directories(boomrt_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(boomrt_core PUBLIC Eigen3::Eigen)
target_compile_features(boomrt_core PUBLIC cxx_std_17)
# Eigen must never reach for the heap behind our back; fixed sizes only.
target_compile_definitions(boomrt_core PUBLIC EIGEN_MPL2_ONLY EIGEN_DONT_PARALLELIZE)
target_compile_definitions(boomrt_core PRIVATE EIGEN_NO_IO EIGEN_NO_MALLOC)
target_compile_options(boomrt_core PRIVATE -fno-exceptions -fno-rtti)
boomrt_strict(boomrt_core)

# Size report (text/data/bss) of the core archive, for the bare-metal figures in the README.
find_program(BOOMRT_SIZE_TOOL NAMES ${CMAKE_SIZE} size)
if(BOOMRT_SIZE_TOOL)
  add_custom_target(core-size
    COMMAND ${BOOMRT_SIZE_TOOL} -t $<TARGET_FILE:boomrt_core>
    DEPENDS boomrt_core
    COMMENT "text/data/bss of core/")
endif()
