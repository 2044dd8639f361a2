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
