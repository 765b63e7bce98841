# firmware/CMakeLists.txt: hamilton on Cortex-M, as a firmware project takes it (add_subdirectory
# of HAMILTON_SOURCE_DIR, default: this folder's parent), built for one target a build directory
# and run under qemu-system-arm from ctest:
#   cmake -S firmware -B build/fw-m4f -DCMAKE_TOOLCHAIN_FILE=$PWD/firmware/toolchain-arm-none-eabi.cmake \
#         -DHAMILTON_FIRMWARE_TARGET=m4f          # m0 (microbit), m3 (mps2-an385), m4f (mps2-an386), m7 (mps2-an500)
#   cmake --build build/fw-m4f && ctest --test-dir build/fw-m4f -V
# The tests:
#   firmware.<target>.same_bits_math      hamilton::math's compile-time tables against the run-time
#   firmware.<target>.same_bits_rotation  calls on the target, bit for bit (status: functions that differ)
#   firmware.<target>.libgcc_dadd         the reproducer of libgcc's ARMv7-M __aeabi_dadd rounding (exponent
#                                         difference 33): wrong sums exactly as predicted on m3/m4f, none on m0/m7
#   firmware.<target>.symbols             an image of every public operation, float and double: no heap,
#                                         new/delete, __cxa_*, unwinding, typeinfo, errno, stdio, libm;
#                                         empty .ARM.exidx; its sizes and RAM
#   firmware.<target>.symbols_float       the same, float only, and whether it links soft-double helpers
#   firmware.<target>.symbols_enforce     the full image in ENFORCE mode (the default of a build without
#                                         NDEBUG): what the default handler brings
#   firmware.<target>.no_fused_multiply_add  (m4f, m7) no vfma/vfms/vfnma/vfnms in any image: the
#                                         -ffp-contract=off that hamilton's target exports reaches these files
cmake_minimum_required(VERSION 3.21)
project(hamilton_firmware LANGUAGES CXX)
enable_testing()

if(NOT CMAKE_CROSSCOMPILING OR NOT HAMILTON_FIRMWARE_MACHINE)
  message(FATAL_ERROR "configure firmware/ with -DCMAKE_TOOLCHAIN_FILE=<absolute path>/firmware/toolchain-arm-none-eabi.cmake")
endif()
# The target's CPU and ABI flags and the bare-metal link, on every file: the toolchain file puts
# them in the initial CMAKE_CXX_FLAGS, which a -DCMAKE_CXX_FLAGS=... on the first configure replaces
separate_arguments(cpu_flags UNIX_COMMAND "${HAMILTON_FIRMWARE_CPU_FLAGS}")
if(NOT CMAKE_CXX_FLAGS MATCHES "-mcpu=")
  add_compile_options(${cpu_flags} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti)
endif()
if(NOT CMAKE_EXE_LINKER_FLAGS MATCHES "-mcpu=")
  add_link_options(${cpu_flags} -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections)
endif()
set(HAMILTON_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/.. CACHE PATH "hamilton's source folder")
add_subdirectory(${HAMILTON_SOURCE_DIR} hamilton)

# What keeps the bits the same must come with hamilton's target: nothing here adds -ffp-contract
get_target_property(hamilton_options hamilton::hamilton INTERFACE_COMPILE_OPTIONS)
if(NOT hamilton_options MATCHES "-ffp-contract=off")
  message(FATAL_ERROR "hamilton::hamilton does not export -ffp-contract=off (its options: ${hamilton_options})")
endif()

# Inputs a table: the microbit's 256 KB of flash holds fewer
if(HAMILTON_FIRMWARE_TARGET STREQUAL "m0")
  set(math_n 256)
  set(rotation_n 24)  # 32 fill 255.6 of its 256 KB
else()
  set(math_n 256)
  set(rotation_n 128)
endif()
set(HAMILTON_FIRMWARE_MATH_N ${math_n} CACHE STRING "Inputs a table of the same-bits math test")
set(HAMILTON_FIRMWARE_ROTATION_N ${rotation_n} CACHE STRING "Inputs a table of the same-bits rotation test")
set(HAMILTON_FIRMWARE_CONTRACT_MODE HAMILTON_CONTRACT_QUICK_ENFORCE CACHE STRING
    "HAMILTON_CONTRACT_MODE of the test programs (QUICK_ENFORCE: a violated precondition traps, and the fault handler exits)")

set(board ${CMAKE_CURRENT_SOURCE_DIR}/boards/${HAMILTON_FIRMWARE_MACHINE}.ld)
add_library(firmware_startup OBJECT startup/startup.cpp)
target_include_directories(firmware_startup PUBLIC startup)
target_compile_features(firmware_startup PUBLIC cxx_std_20)
target_compile_options(firmware_startup PRIVATE -O2 -Wall -Wextra -Werror)
set(CMAKE_CXX_EXTENSIONS OFF)

# firmware_program(<name> <source> [CONTRACT_MODE <mode>] [DEFINITIONS <d>...]): a program for the board
function(firmware_program name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "CONTRACT_MODE" "DEFINITIONS")
  if(NOT arg_CONTRACT_MODE)
    set(arg_CONTRACT_MODE ${HAMILTON_FIRMWARE_CONTRACT_MODE})
  endif()
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS "${board};${CMAKE_CURRENT_SOURCE_DIR}/boards/sections.ld")
  target_link_libraries(${name} PRIVATE hamilton::hamilton firmware_startup)
  target_include_directories(${name} PRIVATE tests)
  target_compile_options(${name} PRIVATE -O2 -Wall -Wextra -Wpedantic -Werror)
  target_compile_definitions(${name} PRIVATE HAMILTON_CONTRACT_MODE=${arg_CONTRACT_MODE})
  target_compile_definitions(${name} PRIVATE HAMILTON_FIRMWARE_TARGET_NAME="${HAMILTON_FIRMWARE_TARGET} on ${HAMILTON_FIRMWARE_MACHINE}"
                             ${arg_DEFINITIONS})
  target_link_options(${name} PRIVATE -L${CMAKE_CURRENT_SOURCE_DIR}/boards -T${board} -Wl,-Map=$<TARGET_FILE:${name}>.map)
endfunction()

firmware_program(same_bits_math tests/same_bits_math.cpp DEFINITIONS HAMILTON_FIRMWARE_MATH_N=${HAMILTON_FIRMWARE_MATH_N})
firmware_program(same_bits_rotation tests/same_bits_rotation.cpp DEFINITIONS HAMILTON_FIRMWARE_ROTATION_N=${HAMILTON_FIRMWARE_ROTATION_N})
# The same-bits programs' software double additions go through tests/dadd_hook.cpp, which can
# replay a call with modelled libgcc sums or correct ones (the known ARMv7-M __aeabi_dadd rounding)
foreach(program same_bits_math same_bits_rotation)
  target_sources(${program} PRIVATE tests/dadd_hook.cpp)
  target_link_options(${program} PRIVATE -Wl,--wrap=__aeabi_dadd -Wl,--wrap=__aeabi_dsub -Wl,--wrap=__aeabi_drsub)
endforeach()
# The reproducer of that rounding: libgcc's own additions against compile-time correctly rounded sums
firmware_program(libgcc_dadd tests/libgcc_dadd.cpp)
firmware_program(symbols tests/symbols.cpp DEFINITIONS HAMILTON_FIRMWARE_SCALARS=3)
firmware_program(symbols_float tests/symbols.cpp DEFINITIONS HAMILTON_FIRMWARE_SCALARS=1)
firmware_program(symbols_enforce tests/symbols.cpp CONTRACT_MODE HAMILTON_CONTRACT_ENFORCE DEFINITIONS HAMILTON_FIRMWARE_SCALARS=3)
# Its handler's fprintf reaches newlib's malloc and _sbrk, which need the heap's start, `end`:
# the boards have no heap, so it is put after .bss here, only for this image to link
target_link_options(symbols_enforce PRIVATE -Wl,--defsym=end=__bss_end)

# The same-bits programs and the symbol images run under QEMU (CMAKE_CROSSCOMPILING_EMULATOR:
# timeout + qemu-system-arm -M <machine> ... -kernel); ctest's own timeout is a second guard
set(prefix firmware.${HAMILTON_FIRMWARE_TARGET})
math(EXPR ctest_timeout "${HAMILTON_FIRMWARE_TIMEOUT} + 30")
foreach(program same_bits_math same_bits_rotation libgcc_dadd)
  add_test(NAME ${prefix}.${program} COMMAND ${program})
  set_tests_properties(${prefix}.${program} PROPERTIES TIMEOUT ${ctest_timeout})
endforeach()

# The symbol tests: the checks that may report a known finding rather than fail
#   soft-double helpers in the float image: the float functions compute in double (issue 9)
#   heap, errno, stdio and abort in the ENFORCE image: the default handler of a hosted build
#   (newlib's arm-none-eabi counts as hosted) writes with fprintf, which brings malloc, and aborts
find_program(HAMILTON_ARM_NM arm-none-eabi-nm REQUIRED)
find_program(HAMILTON_ARM_OBJDUMP arm-none-eabi-objdump REQUIRED)
find_program(HAMILTON_ARM_SIZE arm-none-eabi-size REQUIRED)
set(tools -DNM=${HAMILTON_ARM_NM} -DOBJDUMP=${HAMILTON_ARM_OBJDUMP} -DSIZE=${HAMILTON_ARM_SIZE})
set(script ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_symbols.cmake)
add_test(NAME ${prefix}.symbols COMMAND ${CMAKE_COMMAND} -DIMAGE=$<TARGET_FILE:symbols> ${tools}
         "-DSKIP=soft-double helpers" -P ${script})
add_test(NAME ${prefix}.symbols_float COMMAND ${CMAKE_COMMAND} -DIMAGE=$<TARGET_FILE:symbols_float> ${tools}
         "-DEXPECTED=soft-double helpers" -P ${script})
add_test(NAME ${prefix}.symbols_enforce COMMAND ${CMAKE_COMMAND} -DIMAGE=$<TARGET_FILE:symbols_enforce> ${tools}
         "-DSKIP=soft-double helpers" "-DEXPECTED=heap,errno,printf and stdio,abort and exit" -P ${script})
# and the images run: every operation on the target, no fault
add_test(NAME ${prefix}.symbols_run COMMAND symbols)
set_tests_properties(${prefix}.symbols_run PROPERTIES TIMEOUT ${ctest_timeout} PASS_REGULAR_EXPRESSION "every operation ran")

# No fused multiply-add in the code of any image, where the FPU has it; and the check finds
# them in an object compiled with -ffp-contract=fast (after hamilton's -ffp-contract=off)
if(HAMILTON_FIRMWARE_TARGET MATCHES "^(m4f|m7)$")
  set(fma_script ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_no_fma.cmake)
  add_test(NAME ${prefix}.no_fused_multiply_add
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${HAMILTON_ARM_OBJDUMP}
                   "-DIMAGES=$<TARGET_FILE:same_bits_math>,$<TARGET_FILE:same_bits_rotation>,$<TARGET_FILE:symbols>"
                   -P ${fma_script})
  add_library(contraction_probe OBJECT tests/contraction_probe.cpp)
  target_link_libraries(contraction_probe PRIVATE hamilton::hamilton)
  target_compile_options(contraction_probe PRIVATE -O2)
  set_source_files_properties(tests/contraction_probe.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=fast)
  add_test(NAME ${prefix}.no_fused_multiply_add_can_fail
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${HAMILTON_ARM_OBJDUMP} "-DIMAGES=$<TARGET_OBJECTS:contraction_probe>"
                   -DEXPECT_FOUND=ON -P ${fma_script})
endif()
