# What `cmake --install` puts down (GNUInstallDirs), and the CMake package that lets
# a project find_package(boomrt CONFIG) from the install prefix or from this build
# tree. Layout: docs/install.md.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(BOOMRT_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/boomrt)

# Exported libraries: boomrt_<part> is boomrt::<part>; core's areas are core_<area>.
get_property(boomrt_core_area_targets GLOBAL PROPERTY BOOMRT_CORE_AREA_TARGETS)
string(REPLACE "boomrt_" "" boomrt_exported_parts "${boomrt_core_area_targets}")
list(APPEND boomrt_exported_parts core version)
if(NOT BOOMRT_CORE_ONLY)
  list(APPEND boomrt_exported_parts hal machine_file platform allocation_counter plant plant_io)
  set(BOOMRT_HOST_PARTS TRUE)
else()
  set(BOOMRT_HOST_PARTS FALSE)
endif()

foreach(part ${boomrt_exported_parts})
  set(target boomrt_${part})
  if(NOT TARGET ${target})
    continue()
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${part})
  install(TARGETS ${target} EXPORT boomrtTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # Each library's public headers are its include/ folder (core's areas share one).
  get_target_property(source_dir ${target} SOURCE_DIR)
  if(EXISTS ${source_dir}/include AND NOT source_dir IN_LIST boomrt_installed_header_dirs)
    list(APPEND boomrt_installed_header_dirs ${source_dir})
    install(DIRECTORY ${source_dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()
install(FILES ${BOOMRT_GENERATED_INCLUDE_DIR}/boomrt/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/boomrt)

if(BOOMRT_MACHINE_DATA)
  install(FILES ${BOOMRT_MACHINE_DATA} DESTINATION ${CMAKE_INSTALL_DATADIR}/boomrt/config)
endif()

install(EXPORT boomrtTargets NAMESPACE boomrt:: DESTINATION ${BOOMRT_CMAKE_INSTALL_DIR})
# The same targets for a build tree: -Dboomrt_DIR=<build> or CMAKE_PREFIX_PATH=<build>.
export(EXPORT boomrtTargets NAMESPACE boomrt:: FILE ${PROJECT_BINARY_DIR}/boomrtTargets.cmake)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/boomrtConfig.cmake.in
  ${PROJECT_BINARY_DIR}/boomrtConfig.cmake
  INSTALL_DESTINATION ${BOOMRT_CMAKE_INSTALL_DIR})
# 0.x: a minor version may break the interface, so only the same minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/boomrtConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/boomrtConfig.cmake ${PROJECT_BINARY_DIR}/boomrtConfigVersion.cmake
  DESTINATION ${BOOMRT_CMAKE_INSTALL_DIR})
