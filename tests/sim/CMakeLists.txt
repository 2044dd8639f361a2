# boomrt sim as a user runs it: closed-loop scenarios over the in-process bus, their
# outputs, scenario files and their errors, fault reactions; the step-response meter.
if(TARGET boomrt)
  boomrt_add_cli_test(boomrt_sim_cli_test SOURCES sim_cli_test.cpp LABELS unit cli sim)
endif()
# The fault matrix's cases in two-loop lockstep on the host, with the guest's machine
# file (made by the same script the guest's image is packed with).
if(TARGET boomrt)
  set(fm_machine ${CMAKE_CURRENT_BINARY_DIR}/fault_matrix_100hz.toml)
  set(fm_script ${PROJECT_SOURCE_DIR}/tests/hil/fault-matrix/guest-machine-file.sh)
  add_custom_command(OUTPUT ${fm_machine}
    COMMAND sh -c "'${fm_script}' 100 > '${fm_machine}.tmp' && mv '${fm_machine}.tmp' '${fm_machine}'"
    DEPENDS ${fm_script} ${PROJECT_SOURCE_DIR}/config/f450_boom.toml VERBATIM)
  add_custom_target(boomrt_fault_matrix_machine_file DEPENDS ${fm_machine})
  # Label slow: ~50 runs of the tool, 10 minutes under ASan at -O0 (the host suite runs it).
  boomrt_add_cli_test(boomrt_fault_matrix_two_loops_test SOURCES fault_matrix_two_loops_test.cpp
    LABELS unit cli sim slow)
  target_compile_definitions(boomrt_fault_matrix_two_loops_test PRIVATE BOOMRT_FM_MACHINE_FILE="${fm_machine}")
  add_dependencies(boomrt_fault_matrix_two_loops_test boomrt_fault_matrix_machine_file)
  # The chassis tilt sensor through the closed loop: attitude signs, estimate vs truth, tilt faults.
  boomrt_add_cli_test(boomrt_sim_tilt_test SOURCES sim_tilt_test.cpp LABELS unit cli sim)
  # Bucket-tip set points closed loop: the built-in tip scenarios, the tip reached and
  # held, the truck's wheel loads stable vs nearest and before vs after a rebalance.
  boomrt_add_cli_test(boomrt_sim_tip_test SOURCES sim_tip_test.cpp LABELS unit cli sim)
  # Both machine files through every built-in scenario (16 runs at 1 kHz: slow under qemu-user).
  boomrt_add_cli_test(boomrt_builtin_scenarios_supervised_test SOURCES builtin_scenarios_supervised_test.cpp
    LABELS unit cli sim slow)
endif()
boomrt_add_gtest(boomrt_settling_test SOURCES settling_test.cpp LIBS boomrt::sim_runner LABELS unit sim)
# Parts of one run: the operator's console and the lockstep ECU's release schedule.
boomrt_add_gtest(boomrt_sim_run_parts_test SOURCES operator_console_test.cpp ecu_release_schedule_test.cpp
  LIBS boomrt::sim_runner LABELS unit sim)
# Truth and belief: the payload estimated closed loop (the README's table), the
# overload refused, the boom weighed on its valves before it moves (~25 runs).
if(TARGET boomrt)
  boomrt_add_cli_test(boomrt_payload_belief_scenarios_test SOURCES payload_belief_scenarios_test.cpp
    LABELS unit cli sim slow)
endif()
# The bus capture read by third-party tools: boomrt sim --candump, read back with
# python-can's candump log reader and decoded with canmatrix against the DBC, its
# positions and commands checked against run.csv (tests/sim/candump_check.py).
# Both references are required (Debian python3-can, python3-canmatrix: scripts/deps/can.txt).
# The shell-run tests below start the tool through the cross build's emulator, if any.
set(launcher "")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "' '" launcher)
  set(launcher "'${launcher}' ")
endif()
if(TARGET boomrt)
  boomrt_require_debian_python(IMPORT "can, canmatrix.formats" PACKAGES "python3-can python3-canmatrix"
                               FOR "the bus capture test")
  set(capture_dir ${CMAKE_CURRENT_BINARY_DIR}/candump_capture)
  add_test(NAME sim_candump_capture_decodes_as_run_csv
    COMMAND sh -c "rm -rf '${capture_dir}' && ${launcher}'$<TARGET_FILE:boomrt>' sim --scenario paper-sim1 --duration 1 --no-plots --out '${capture_dir}' --candump '${capture_dir}/bus.log' >/dev/null && '${BOOMRT_DEBIAN_PYTHON3}' '${CMAKE_CURRENT_SOURCE_DIR}/candump_check.py' '${PROJECT_SOURCE_DIR}/config/boomrt.dbc' '${capture_dir}/bus.log' '${capture_dir}/run.csv'")
  set_tests_properties(sim_candump_capture_decodes_as_run_csv PROPERTIES LABELS "unit;cli;sim;crosscheck")
  # The same with tip set points: the operator's TipSetPoint frames and the ECU's TipStatus
  # (its state, refusal and path as run.csv has them) in the capture.
  set(tip_capture_dir ${CMAKE_CURRENT_BINARY_DIR}/candump_tip_capture)
  add_test(NAME sim_candump_tip_capture_decodes_as_run_csv
    COMMAND sh -c "rm -rf '${tip_capture_dir}' && ${launcher}'$<TARGET_FILE:boomrt>' sim --scenario tip-reach-side --duration 2 --no-plots --out '${tip_capture_dir}' --candump '${tip_capture_dir}/bus.log' >/dev/null && '${BOOMRT_DEBIAN_PYTHON3}' '${CMAKE_CURRENT_SOURCE_DIR}/candump_check.py' '${PROJECT_SOURCE_DIR}/config/boomrt.dbc' '${tip_capture_dir}/bus.log' '${tip_capture_dir}/run.csv' --tip")
  set_tests_properties(sim_candump_tip_capture_decodes_as_run_csv PROPERTIES LABELS "unit;cli;sim;crosscheck")
  boomrt_add_gtest(boomrt_candump_line_test SOURCES candump_line_test.cpp LIBS boomrt::sim_runner LABELS unit sim)
endif()
# Ctrl-C: the run stops at the next period, says so in its summary and exits 130.
if(TARGET boomrt)
  set(interrupt_dir ${CMAKE_CURRENT_BINARY_DIR}/interrupted_run)
  add_test(NAME sim_interrupted_run_says_so_and_exits_130
    COMMAND sh -c "rm -rf '${interrupt_dir}'; ${launcher}'$<TARGET_FILE:boomrt>' sim --scenario paper-sim1 --duration 3000 --no-plots --out '${interrupt_dir}' >/dev/null 2>&1 & pid=$!; sleep 3; kill -INT $pid; wait $pid; rc=$?; echo exit $rc; test $rc -eq 130 && ${BOOMRT_DEBIAN_PYTHON3} -c 'import json, sys; sys.exit(json.load(open(sys.argv[1]))[\"interrupted\"] is not True)' '${interrupt_dir}/summary.json' && test ! -e '${interrupt_dir}/run.csv.tmp'")
  set_tests_properties(sim_interrupted_run_says_so_and_exits_130 PROPERTIES LABELS "unit;cli;sim")
endif()
