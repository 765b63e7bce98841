# The same-bits tests (tests/math/same_bits_*.cpp: the math functions and the rotation tables,
# compile-time tables against the same calls at run time) built as a user builds them: hamilton
# from its installed package or as a subproject, the user's flags, and no -ffp-contract of the
# tests' own: what keeps the bits the same must come with hamilton.
#   HAMILTON_VIA          find_package (the default), pkg-config (hamilton.pc through CMake's
#                         FindPkgConfig; "SKIPPED: no pkg-config" without one), or add_subdirectory
#                         (of HAMILTON_SOURCE_DIR)
#   HAMILTON_USER_FLAGS   the user's own flags, e.g. "-march=native" (default: none)
#   HAMILTON_LAST_FLAGS   flags put after every other, hamilton's too, on the tests' files: with
#                         -ffp-contract=fast the tests must fail (a check of the check)
#   HAMILTON_EXPECTED_DIR, HAMILTON_EXPECTED_PREFIX   where find_package / pkg-config must find hamilton
# Without Catch2 v2 or (for HAMILTON_VIA=pkg-config) pkg-config, it says "SKIPPED: no ..." and
# defines no test.
# Where the user's flags give no fused multiply-add on x86-64 (-march=native on a processor without
# FMA), a second build adds -mfma; it runs under `qemu-x86_64 -cpu max` if the processor has no
# FMA, and is skipped with a message where neither is there. Cross-compiled (with
# cmake/toolchains/aarch64-linux-gnu.cmake), the tests run under the toolchain's emulator.
cmake_minimum_required(VERSION 3.21)
project(hamilton_same_bits_consumer LANGUAGES CXX)
enable_testing()

if(NOT HAMILTON_VIA)
  set(HAMILTON_VIA find_package)
endif()
if(HAMILTON_VIA STREQUAL "find_package")
  find_package(hamilton 0.1 REQUIRED)
  message(STATUS "found hamilton ${hamilton_VERSION} in ${hamilton_DIR}")
  if(DEFINED HAMILTON_EXPECTED_DIR)
    file(REAL_PATH "${hamilton_DIR}" found)
    file(REAL_PATH "${HAMILTON_EXPECTED_DIR}" expected)
    if(NOT found STREQUAL expected)
      message(FATAL_ERROR "found hamilton in ${found}, expected ${expected}")
    endif()
  endif()
  set(hamilton_target hamilton::hamilton)
elseif(HAMILTON_VIA STREQUAL "pkg-config")
  find_package(PkgConfig QUIET)
  if(NOT PKG_CONFIG_FOUND)
    message("SKIPPED: no pkg-config on this machine")
    return()
  endif()
  pkg_check_modules(hamilton REQUIRED IMPORTED_TARGET hamilton)  # searches CMAKE_PREFIX_PATH too
  message(STATUS "pkg-config: hamilton ${hamilton_VERSION} in ${hamilton_PREFIX}, cflags ${hamilton_CFLAGS}")
  if(DEFINED HAMILTON_EXPECTED_PREFIX)
    file(REAL_PATH "${hamilton_PREFIX}" found)
    file(REAL_PATH "${HAMILTON_EXPECTED_PREFIX}" expected)
    if(NOT found STREQUAL expected)
      message(FATAL_ERROR "pkg-config found hamilton in ${found}, expected ${expected}")
    endif()
  endif()
  set(CMAKE_CXX_STANDARD 20)  # hamilton.pc says "needs -std=c++20"; the user adds it
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(hamilton_target PkgConfig::hamilton)
elseif(HAMILTON_VIA STREQUAL "add_subdirectory")
  if(NOT HAMILTON_SOURCE_DIR)
    message(FATAL_ERROR "HAMILTON_VIA=add_subdirectory needs -DHAMILTON_SOURCE_DIR=<hamilton's source>")
  endif()
  add_subdirectory(${HAMILTON_SOURCE_DIR} hamilton)
  set(hamilton_target hamilton::hamilton)
else()
  message(FATAL_ERROR "HAMILTON_VIA is ${HAMILTON_VIA}: find_package, pkg-config or add_subdirectory")
endif()

# The tests: every same_bits_*.cpp of tests/math
set(math_tests ${CMAKE_CURRENT_SOURCE_DIR}/../../math)
file(GLOB sources CONFIGURE_DEPENDS ${math_tests}/same_bits_*.cpp)
if(NOT sources)
  message(FATAL_ERROR "no same_bits_*.cpp in ${math_tests}")
endif()
if(HAMILTON_LAST_FLAGS)
  separate_arguments(last_flags UNIX_COMMAND "${HAMILTON_LAST_FLAGS}")
  set_source_files_properties(${sources} PROPERTIES COMPILE_OPTIONS "${last_flags}")  # after the target's
  message(STATUS "last on every test file: ${HAMILTON_LAST_FLAGS}")
endif()

# Catch2 v2, header-only: only its own folder is made visible (through a link in the build
# tree), so that a cross build sees no other host header; the main is compiled here.
find_path(HAMILTON_CATCH2_INCLUDE_DIR catch2/catch.hpp NO_CMAKE_FIND_ROOT_PATH
  PATHS /usr/include /usr/local/include DOC "The folder that holds catch2/catch.hpp (Catch2 v2)")
if(NOT HAMILTON_CATCH2_INCLUDE_DIR)
  message("SKIPPED: no Catch2 v2 (catch2/catch.hpp): install catch2, or set HAMILTON_CATCH2_INCLUDE_DIR")
  return()
endif()
set(catch2_include ${CMAKE_CURRENT_BINARY_DIR}/catch2_include)
file(MAKE_DIRECTORY ${catch2_include})
file(CREATE_LINK ${HAMILTON_CATCH2_INCLUDE_DIR}/catch2 ${catch2_include}/catch2 SYMBOLIC)
add_library(same_bits_main OBJECT main.cpp)
target_include_directories(same_bits_main SYSTEM PUBLIC ${catch2_include})
target_compile_features(same_bits_main PUBLIC cxx_std_20)

set(warnings "")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(warnings -Wall -Wextra -Wpedantic -Werror)
endif()

# same_bits_build(name COMMAND_PREFIX command... FLAGS flag...): the tests built with FLAGS,
# run as ctest test same_bits.<name> (through COMMAND_PREFIX, e.g. an emulator, if given)
function(same_bits_build name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "COMMAND_PREFIX;FLAGS")
  add_executable(same_bits_${name} ${sources} target.cpp)
  target_link_libraries(same_bits_${name} PRIVATE ${hamilton_target} same_bits_main)
  target_compile_options(same_bits_${name} PRIVATE ${arg_FLAGS} ${warnings})
  if(arg_COMMAND_PREFIX)
    add_test(NAME same_bits.${name} COMMAND ${arg_COMMAND_PREFIX} $<TARGET_FILE:same_bits_${name}>)
  else()
    add_test(NAME same_bits.${name} COMMAND same_bits_${name})  # a target's name: cross-compiled, through the emulator
  endif()
  set_tests_properties(same_bits.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endfunction()

include(CheckCXXSourceCompiles)
# compiles(<result variable> <flags> [FMA]): whether the compiler takes <flags>; with FMA, whether
# they also tell it that the target has fused multiply-add
function(compiles out flags)
  set(CMAKE_REQUIRED_FLAGS "${flags}")
  set(CMAKE_REQUIRED_QUIET ON)
  set(source "int main() { return 0; }")
  if(ARGN STREQUAL "FMA")
    string(PREPEND source "#if !defined(__FMA__) && !defined(__ARM_FEATURE_FMA)\n#error no FMA\n#endif\n")
  endif()
  check_cxx_source_compiles("${source}" ${out})
  set(${out} ${${out}} PARENT_SCOPE)
endfunction()

separate_arguments(user_flags UNIX_COMMAND "${HAMILTON_USER_FLAGS}")
compiles(same_bits_user_flags_work "${HAMILTON_USER_FLAGS}")
if(NOT same_bits_user_flags_work)
  message(FATAL_ERROR "${CMAKE_CXX_COMPILER} does not take the user's flags \"${HAMILTON_USER_FLAGS}\"")
endif()
compiles(same_bits_user_fma "${HAMILTON_USER_FLAGS}" FMA)
same_bits_build(user FLAGS ${user_flags})
if(same_bits_user_fma)
  message(STATUS "same bits: \"${HAMILTON_USER_FLAGS}\" is for a target with fused multiply-add")
else()
  message(STATUS "same bits: \"${HAMILTON_USER_FLAGS}\" gives no fused multiply-add on this target")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    compiles(same_bits_mfma_works "${HAMILTON_USER_FLAGS} -mfma" FMA)
  endif()
  if(NOT same_bits_mfma_works)
    message(STATUS "same bits: SKIPPED the -mfma build (not an x86-64 target, or ${CMAKE_CXX_COMPILER_ID} does not take -mfma)")
  else()
    # Run as it is where the processor has FMA; elsewhere under QEMU's emulation of a processor
    # with it, or it skips itself (main.cpp)
    set(prefix "")
    set(how "")
    if(EXISTS /proc/cpuinfo)
      file(STRINGS /proc/cpuinfo fma_flags REGEX "^flags.* fma( |$)" LIMIT_COUNT 1)
    endif()
    if(NOT fma_flags)
      find_program(HAMILTON_QEMU_X86_64 qemu-x86_64)
      if(HAMILTON_QEMU_X86_64)
        set(prefix ${HAMILTON_QEMU_X86_64} -cpu max)
        set(how ", run under ${prefix}")
      endif()
    endif()
    message(STATUS "same bits: also built with \"${HAMILTON_USER_FLAGS} -mfma\"${how}")
    same_bits_build(mfma COMMAND_PREFIX ${prefix} FLAGS ${user_flags} -mfma)
  endif()
endif()

