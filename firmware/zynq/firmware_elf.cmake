# The ARM build of the console firmware (firmware/zynq/): the same C files
# as the host build, the Zynq HAL and start-up, cross-compiled for the
# PS's Cortex-A9 with Debian's arm-none-eabi-gcc and newlib (nano), into
# ${CMAKE_BINARY_DIR}/edflow-firmware.elf, the image `edflow-vp run` runs
# on the instruction-set simulator by default. Without the cross compiler
# the build goes on and runs use the host-compiled firmware.
find_program(EDFLOW_ARM_GCC arm-none-eabi-gcc)
set(EDFLOW_FIRMWARE_ELF ${CMAKE_BINARY_DIR}/edflow-firmware.elf)
if(NOT EDFLOW_ARM_GCC)
  message(STATUS "arm-none-eabi-gcc not found: edflow-firmware.elf is not built; runs use the "
                 "host-compiled firmware and the ISS tests are skipped (setup.sh installs it)")
  return()
endif()
set(fw ${CMAKE_CURRENT_SOURCE_DIR})
set(EDFLOW_FIRMWARE_ARM_SOURCES
    ${fw}/zynq/startup.S ${fw}/zynq/hal_zynq.c ${fw}/console.c ${fw}/firmware_main.c
    ${fw}/pl_ips.c ${fw}/playback.c ${fw}/uart_io.c)
file(GLOB fw_headers ${fw}/*.h ${fw}/zynq/*.h)
add_custom_command(
  OUTPUT ${EDFLOW_FIRMWARE_ELF}
  COMMAND ${EDFLOW_ARM_GCC} -mcpu=cortex-a9 -marm -mfloat-abi=soft -O2 -g -std=c11
          -Wall -Wextra -Wshadow -pedantic -Werror=implicit-function-declaration -ffreestanding
          -nostartfiles --specs=nano.specs -I${CMAKE_SOURCE_DIR} -T ${fw}/zynq/zynq_ps.ld
          -Wl,--gc-sections -o ${EDFLOW_FIRMWARE_ELF} ${EDFLOW_FIRMWARE_ARM_SOURCES} -lc -lgcc
  DEPENDS ${EDFLOW_FIRMWARE_ARM_SOURCES} ${fw_headers} ${fw}/zynq/zynq_ps.ld
  COMMENT "Cross-compiling the PS firmware for the Cortex-A9: edflow-firmware.elf"
  VERBATIM)
add_custom_target(edflow_firmware_elf ALL DEPENDS ${EDFLOW_FIRMWARE_ELF})
