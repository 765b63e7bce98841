# Cross-compiling for 64-bit Arm Linux with Debian's g++-aarch64-linux-gnu (GCC 12), the programs
# run under Debian's qemu-user (qemu-aarch64), so that ctest runs the tests as it does natively:
#   cmake -S <project> -B build -DCMAKE_TOOLCHAIN_FILE=<absolute path>/cmake/toolchains/aarch64-linux-gnu.cmake
# scripts/test's aarch64 build uses it for the same-bits tests (tests/consumer/same_bits).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc-12)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++-12)

# Libraries, headers and packages from the target's tree only; programs from the host
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# add_test runs a target's program through this; -L is where the target's loader and libc are
find_program(HAMILTON_QEMU_AARCH64 qemu-aarch64 DOC "QEMU's user-mode emulator for AArch64 (Debian: qemu-user)")
if(HAMILTON_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${HAMILTON_QEMU_AARCH64} -L /usr/aarch64-linux-gnu)
else()
  message(WARNING "qemu-aarch64 not found (Debian: apt-get install qemu-user): the tests will not run")
endif()
