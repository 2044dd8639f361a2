# tool_options/: the command line of every boomrt tool (boomrt, boomrt-ecu,
# boomrt-loopbench, boomrt-cpu-gaps): `--name value` and `--name=value` options and
# locale-independent numbers (std::from_chars). Depends on nothing of boomrt; linked
# by the tools, never by a library users install.
add_library(boomrt_tool_options STATIC src/number_text.cpp src/option_parser.cpp)
add_library(boomrt::tool_options ALIAS boomrt_tool_options)
target_include_directories(boomrt_tool_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
boomrt_strict(boomrt_tool_options)
