# vcan hardware-in-the-loop suite (label hil): run-hil.sh boots an arm64 Debian
# kernel with vcan under qemu-system-aarch64 on hosts without CAN (or runs directly
# on a host with vcan) and exits with the guest's result. The guest programs are a
# separate cross-built project (guest/), so they are not added here.
# RUN_SERIAL: TCG emulation wants both cores; the flood case measures a loaded guest.
find_program(BOOMRT_BASH bash REQUIRED)
add_test(NAME hil_vcan_socketcan
         COMMAND ${BOOMRT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run-hil.sh)
set_tests_properties(hil_vcan_socketcan PROPERTIES
  LABELS "hil"
  TIMEOUT 540
  RUN_SERIAL TRUE)
