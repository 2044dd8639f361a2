# boomrt::version: the generated header boomrt/version.hpp (project version and,
# when configured from a git checkout, `git describe`). Run at configure time only,
# so a commit does not rebuild anything until CMake runs again.
include(GNUInstallDirs)

set(BOOMRT_GIT_DESCRIBE "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE BOOMRT_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET RESULT_VARIABLE git_result)
  if(NOT git_result EQUAL 0)
    set(BOOMRT_GIT_DESCRIBE "")
  endif()
endif()
set(BOOMRT_VERSION_STRING "${PROJECT_VERSION}")
if(BOOMRT_GIT_DESCRIBE)
  string(APPEND BOOMRT_VERSION_STRING " (git ${BOOMRT_GIT_DESCRIBE})")
endif()

set(BOOMRT_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated/include)
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in ${BOOMRT_GENERATED_INCLUDE_DIR}/boomrt/version.hpp @ONLY)

add_library(boomrt_version INTERFACE)
add_library(boomrt::version ALIAS boomrt_version)
set_target_properties(boomrt_version PROPERTIES EXPORT_NAME version)
target_include_directories(boomrt_version INTERFACE
  $<BUILD_INTERFACE:${BOOMRT_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
