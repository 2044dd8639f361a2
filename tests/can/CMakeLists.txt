# CAN codec tests: the C++ codec against config/boomrt.dbc (parsed here), the CRC
# and E2E receiver against independent references, the dispatcher, no-allocation.
add_library(boomrt_dbc_test_support STATIC dbc_parser.cpp dbc_bindings.cpp)
target_include_directories(boomrt_dbc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(boomrt_dbc_test_support PUBLIC boomrt::core)
boomrt_strict(boomrt_dbc_test_support)

boomrt_add_gtest(test_can_dbc
  SOURCES test_dbc_codec.cpp
  LIBS boomrt_dbc_test_support)
boomrt_add_gtest(test_can_e2e
  SOURCES test_e2e.cpp)
boomrt_add_gtest(test_can_codec
  SOURCES test_codec.cpp)
boomrt_add_gtest(test_can_dispatcher
  SOURCES test_dispatcher.cpp)
boomrt_add_gtest(test_can_ssi2
  SOURCES test_ssi2.cpp)
boomrt_add_gtest(test_can_tip
  SOURCES test_tip_messages.cpp)

# Cross-check with a third-party DBC decoder: frames from the C++ encoder decoded by
# canmatrix (Debian python3-canmatrix, scripts/deps/can.txt), run by Debian's own
# python3 because canmatrix is a Debian package. The reference is required: without
# it configuring fails, and the test fails (never skips) if it disappears later.
add_executable(can_dump_frames dump_frames.cpp)
target_link_libraries(can_dump_frames PRIVATE boomrt_dbc_test_support)
boomrt_strict(can_dump_frames)
# sh -c tests run target binaries themselves: in a cross build, through the emulator.
set(run_target "")
if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
  foreach(arg IN LISTS CMAKE_CROSSCOMPILING_EMULATOR)
    string(APPEND run_target "'${arg}' ")
  endforeach()
endif()
boomrt_require_debian_python(IMPORT "canmatrix.formats" PACKAGES "python3-canmatrix" FOR "the DBC cross-check")
set(dump ${CMAKE_CURRENT_BINARY_DIR}/codec_frames.txt)
add_test(NAME can_dbc_canmatrix_crosscheck
  COMMAND sh -c "${run_target}'$<TARGET_FILE:can_dump_frames>' '${CMAKE_CURRENT_SOURCE_DIR}/../../config/boomrt.dbc' '${dump}' 300 && '${BOOMRT_DEBIAN_PYTHON3}' '${CMAKE_CURRENT_SOURCE_DIR}/canmatrix_check.py' '${CMAKE_CURRENT_SOURCE_DIR}/../../config/boomrt.dbc' '${dump}'")
set_tests_properties(can_dbc_canmatrix_crosscheck PROPERTIES LABELS "unit;crosscheck")
