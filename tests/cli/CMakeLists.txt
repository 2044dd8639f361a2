# The boomrt tool run as a user runs it: argument handling, JSON output, config errors.
if(TARGET boomrt)
  foreach(t cli config_errors truck_cli)
    boomrt_add_gtest(boomrt_${t}_test SOURCES ${t}_test.cpp LIBS boomrt::config LABELS unit cli)
    target_compile_definitions(boomrt_${t}_test PRIVATE BOOMRT_CLI="$<TARGET_FILE:boomrt>")
    add_dependencies(boomrt_${t}_test boomrt)
  endforeach()
endif()
