# The boomrt tool run as a user runs it: argument handling, JSON output, config errors,
# the default machine file beside the executable, --version.
if(TARGET boomrt)
  foreach(t cli config_errors truck_cli default_machine_file)
    boomrt_add_cli_test(boomrt_${t}_test SOURCES ${t}_test.cpp LIBS boomrt::machine_file boomrt::version LABELS unit cli)
  endforeach()
endif()
