# Core boom dynamics: cross-checks, properties, no-allocation and symbol checks.
set(core_libs boomrt::machine_file)

boomrt_add_gtest(boomrt_kdl_crosscheck_test SOURCES kdl_crosscheck_test.cpp LIBS ${core_libs} ${orocos_kdl_LIBRARIES} LABELS unit crosscheck)
target_include_directories(boomrt_kdl_crosscheck_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
boomrt_add_gtest(boomrt_momentum_test SOURCES momentum_test.cpp LIBS ${core_libs})
boomrt_add_gtest(boomrt_properties_test SOURCES properties_test.cpp LIBS ${core_libs})
boomrt_add_gtest(boomrt_no_allocation_test SOURCES no_allocation_test.cpp LIBS ${core_libs})

find_program(BOOMRT_NM NAMES ${CMAKE_NM} nm)
get_property(core_area_targets GLOBAL PROPERTY BOOMRT_CORE_AREA_TARGETS)
set(core_archives "")
foreach(target ${core_area_targets})
  list(APPEND core_archives $<TARGET_FILE:${target}>)
endforeach()
list(JOIN core_archives "," core_archives)
add_test(NAME core_archive_has_no_heap_exception_or_rtti_symbols
         COMMAND ${CMAKE_COMMAND} -DNM=${BOOMRT_NM} -DARCHIVES=${core_archives}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_symbols.cmake)
set_tests_properties(core_archive_has_no_heap_exception_or_rtti_symbols PROPERTIES LABELS unit)
get_property(core_area_graph GLOBAL PROPERTY BOOMRT_CORE_AREA_GRAPH)
add_test(NAME core_areas_include_only_the_areas_they_link
         COMMAND ${CMAKE_COMMAND} -DGRAPH=${core_area_graph} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_area_includes.cmake)
set_tests_properties(core_areas_include_only_the_areas_they_link PROPERTIES LABELS unit)
boomrt_add_gtest(boomrt_sincos_test SOURCES sincos_test.cpp)
boomrt_add_gtest(boomrt_atan2_fixed_cost_test SOURCES atan2_fixed_cost_test.cpp)
boomrt_add_gtest(boomrt_tip_kinematics_test SOURCES tip_kinematics_test.cpp LIBS ${core_libs})
