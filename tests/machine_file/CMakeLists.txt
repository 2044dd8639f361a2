# The machine-file loader (machine_file/): the shared TOML reader and the machine
# file's keys.
boomrt_add_gtest(boomrt_machine_file_tests
  SOURCES test_toml_reader.cpp test_config_reaction_times.cpp test_config_tilt_keys.cpp
  LIBS boomrt::machine_file PkgConfig::TOMLPP
  LABELS unit)
