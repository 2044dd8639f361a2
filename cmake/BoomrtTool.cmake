# boomrt_tool(target): a command-line tool that is installed to bindir and prints
# boomrt::version for --version. It finds its default machine file beside itself,
# at <tool dir>/BOOMRT_CONFIG_DIR_FROM_BINDIR (the install layout, bindir to
# datadir/boomrt/config); the build tree gets a copy of config/ at that place
# relative to each tool, so built and installed tools both work without a source path.
include(GNUInstallDirs)

file(RELATIVE_PATH BOOMRT_CONFIG_DIR_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/boomrt/config)
# The machine files and the DBC, installed and mirrored into the build tree.
file(GLOB BOOMRT_MACHINE_DATA CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/config/*.toml ${PROJECT_SOURCE_DIR}/config/*.dbc)

function(boomrt_tool target)
  get_target_property(out_dir ${target} RUNTIME_OUTPUT_DIRECTORY)
  if(NOT out_dir)
    set(out_dir ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  foreach(file ${BOOMRT_MACHINE_DATA})
    get_filename_component(name ${file} NAME)
    configure_file(${file} ${out_dir}/${BOOMRT_CONFIG_DIR_FROM_BINDIR}/${name} COPYONLY)
  endforeach()
  target_link_libraries(${target} PRIVATE boomrt::version)
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
