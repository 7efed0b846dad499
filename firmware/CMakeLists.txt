# The PS console firmware (thesis A.5) in plain C11 over hal.h: the same
# sources build for a real Zynq with another HAL table. No simulator types.
enable_language(C)
add_library(edflow_firmware STATIC console.c firmware_main.c hal_dispatch.c pl_ips.c playback.c uart_io.c)
set_target_properties(edflow_firmware PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF)
target_compile_options(edflow_firmware PRIVATE -Wall -Wextra -Wshadow -pedantic -Werror=implicit-function-declaration)
target_include_directories(edflow_firmware PUBLIC ${CMAKE_SOURCE_DIR})

# The PS model in the platform runs this firmware, or its ARM build on the
# instruction-set simulator (Unicorn, ps_iss.h).
include(${CMAKE_CURRENT_SOURCE_DIR}/zynq/firmware_elf.cmake)
if(TARGET edflow_platform)
  target_link_libraries(edflow_platform PUBLIC edflow_firmware)
  pkg_check_modules(UNICORN REQUIRED IMPORTED_TARGET unicorn)
  target_link_libraries(edflow_platform PUBLIC PkgConfig::UNICORN)
  if(TARGET edflow_firmware_elf)
    target_compile_definitions(edflow_platform PRIVATE EDFLOW_FIRMWARE_ELF="${EDFLOW_FIRMWARE_ELF}")
    add_dependencies(edflow_platform edflow_firmware_elf)
  endif()
endif()

# The socket-bridge client: drives the virtual AXI4-Lite bus from outside.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bridge_client.c)
  add_executable(edflow-bridge-client bridge_client.c)
  set_target_properties(edflow-bridge-client PROPERTIES C_STANDARD 11 RUNTIME_OUTPUT_DIRECTORY
                        ${CMAKE_BINARY_DIR})
  target_compile_options(edflow-bridge-client PRIVATE -Wall -Wextra -Wshadow -pedantic)
  target_include_directories(edflow-bridge-client PRIVATE ${CMAKE_SOURCE_DIR})
endif()
