# The boomrt tool run as a user runs it: argument handling, JSON output, config errors,
# the default machine file beside the executable, --version, input ranges, plots.
if(TARGET boomrt)
  foreach(t cli config_errors truck_cli default_machine_file input_range plot_output tip_cli)
    boomrt_add_cli_test(boomrt_${t}_test SOURCES ${t}_test.cpp LIBS boomrt::machine_file boomrt::version LABELS unit cli)
  endforeach()
  target_link_libraries(boomrt_plot_output_test PRIVATE nlohmann_json::nlohmann_json)
  # The interrupted-plot case runs the tool through sh with its own PATH.
  set(launcher "")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "' '" launcher)
    set(launcher "'${launcher}' ")
  endif()
  target_compile_definitions(boomrt_plot_output_test PRIVATE BOOMRT_CLI_LAUNCHER="${launcher}")
endif()
# The tools' shared option parser and number reader, in process.
boomrt_add_gtest(boomrt_number_text_test SOURCES number_text_test.cpp LIBS boomrt::tool_options LABELS unit cli)
