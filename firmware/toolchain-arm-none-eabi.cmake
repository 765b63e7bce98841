# firmware/toolchain-arm-none-eabi.cmake: bare-metal Cortex-M with Debian's gcc-arm-none-eabi
# (GCC 12.2, newlib), the programs run under qemu-system-arm with semihosting. One target a build
# directory, chosen by HAMILTON_FIRMWARE_TARGET:
#   m0   Cortex-M0, ARMv6-M, no FPU             QEMU microbit    (nRF51: 256 KB flash, 16 KB RAM)
#   m3   Cortex-M3, ARMv7-M, no FPU             QEMU mps2-an385
#   m4f  Cortex-M4F, single-precision FPU       QEMU mps2-an386  (-mfpu=fpv4-sp-d16 -mfloat-abi=hard)
#   m7   Cortex-M7, double-precision FPU        QEMU mps2-an500  (-mfpu=fpv5-d16 -mfloat-abi=hard)
#   cmake -S firmware -B build/fw-m4f -DCMAKE_TOOLCHAIN_FILE=<absolute path>/firmware/toolchain-arm-none-eabi.cmake \
#         -DHAMILTON_FIRMWARE_TARGET=m4f
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# The compiler checks cannot link a program without a board's startup and linker script
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES HAMILTON_FIRMWARE_TARGET)

set(HAMILTON_FIRMWARE_TARGET m4f CACHE STRING "The Cortex-M target: m0, m3, m4f or m7")
set_property(CACHE HAMILTON_FIRMWARE_TARGET PROPERTY STRINGS m0 m3 m4f m7)
if(HAMILTON_FIRMWARE_TARGET STREQUAL "m0")
  set(hamilton_cpu_flags "-mcpu=cortex-m0 -mthumb -mfloat-abi=soft")
  set(HAMILTON_FIRMWARE_MACHINE microbit)
elseif(HAMILTON_FIRMWARE_TARGET STREQUAL "m3")
  set(hamilton_cpu_flags "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
  set(HAMILTON_FIRMWARE_MACHINE mps2-an385)
elseif(HAMILTON_FIRMWARE_TARGET STREQUAL "m4f")
  set(hamilton_cpu_flags "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
  set(HAMILTON_FIRMWARE_MACHINE mps2-an386)
elseif(HAMILTON_FIRMWARE_TARGET STREQUAL "m7")
  set(hamilton_cpu_flags "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
  set(HAMILTON_FIRMWARE_MACHINE mps2-an500)
else()
  message(FATAL_ERROR "HAMILTON_FIRMWARE_TARGET is '${HAMILTON_FIRMWARE_TARGET}': m0, m3, m4f or m7")
endif()

# The CPU flags go on every compile and link (firmware/CMakeLists.txt adds them again if a
# -DCMAKE_CXX_FLAGS=... on the first configure replaced these initial values) (they choose the multilib: libgcc's soft-float
# helpers, newlib's memcpy). No exceptions, no RTTI, no unwind tables, sections for --gc-sections.
set(HAMILTON_FIRMWARE_CPU_FLAGS "${hamilton_cpu_flags}")
set(CMAKE_C_FLAGS_INIT "${hamilton_cpu_flags} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${hamilton_cpu_flags} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-unwind-tables -fno-asynchronous-unwind-tables")
set(CMAKE_ASM_FLAGS_INIT "${hamilton_cpu_flags}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${hamilton_cpu_flags} -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections")

# Target libraries and headers from the toolchain only; programs from the host
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# add_test runs a target's program through this: the machine, semihosting on (the program's
# output on stdout, its exit status QEMU's), no serial or monitor; killed after
# HAMILTON_FIRMWARE_TIMEOUT seconds, so that a hang fails (the startup's fault handler exits
# at once on a fault)
set(HAMILTON_FIRMWARE_TIMEOUT 120 CACHE STRING "Seconds before a QEMU run is killed")
find_program(HAMILTON_QEMU_SYSTEM_ARM qemu-system-arm DOC "QEMU's Arm system emulator (Debian: qemu-system-arm)")
find_program(HAMILTON_TIMEOUT timeout DOC "coreutils' timeout")
if(HAMILTON_QEMU_SYSTEM_ARM AND HAMILTON_TIMEOUT)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${HAMILTON_TIMEOUT} -k 5 ${HAMILTON_FIRMWARE_TIMEOUT}
      ${HAMILTON_QEMU_SYSTEM_ARM} -M ${HAMILTON_FIRMWARE_MACHINE} -nographic -monitor none -serial none
      -semihosting-config enable=on,target=native -kernel)
else()
  message(WARNING "qemu-system-arm or timeout not found (Debian: apt-get install qemu-system-arm): the tests will not run")
endif()
