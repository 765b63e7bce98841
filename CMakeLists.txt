cmake_minimum_required(VERSION 3.21)
project(hamilton VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only constexpr quaternions and complex numbers for C++20")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Whether the user asked for the parts that need third-party packages (-DHAMILTON_BUILD_TESTS=ON
# on this configure or an earlier one, or a parent project's variable), or left them at their
# default. Found before option(), which resets what it reads; kept in the cache for the next
# configure. See hamilton_skip_or_fail below.
foreach(part IN ITEMS TESTS BENCH)
  get_property(hamilton_help CACHE HAMILTON_BUILD_${part} PROPERTY HELPSTRING)
  if(NOT DEFINED HAMILTON_BUILD_${part})
    set(hamilton_explicit FALSE)  # the first configure, or after -U: the default
  elseif(NOT DEFINED CACHE{HAMILTON_BUILD_${part}} OR hamilton_help MATCHES "specified on the command line"
         OR (HAMILTON_BUILD_${part} AND NOT PROJECT_IS_TOP_LEVEL))
    set(hamilton_explicit TRUE)
  else()
    set(hamilton_explicit "${HAMILTON_BUILD_${part}_EXPLICIT}")
  endif()
  set(HAMILTON_BUILD_${part}_EXPLICIT "${hamilton_explicit}" CACHE INTERNAL "HAMILTON_BUILD_${part} was set by the user")
endforeach()

option(HAMILTON_BUILD_TESTS "Build the tests (the property tests need Catch2, RapidCheck, Eigen, CGAL, MPFR; by default skipped where missing)" ${PROJECT_IS_TOP_LEVEL})
option(HAMILTON_BUILD_PROOFS "Build the static_assert proofs and the compile-fail checks" ${PROJECT_IS_TOP_LEVEL})
option(HAMILTON_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(HAMILTON_BUILD_BENCH "Build the benchmarks and the accuracy report (need Google Benchmark, MPFR; by default skipped where missing)" ${PROJECT_IS_TOP_LEVEL})

# The library: headers only
add_library(hamilton INTERFACE)
add_library(hamilton::hamilton ALIAS hamilton)
target_compile_features(hamilton INTERFACE cxx_std_20)
# No contraction of a*b+c into a fused multiply-add in the code that uses hamilton, so that a
# function computes the same bits at run time as at compile time (see the README's "Same bits").
target_compile_options(hamilton INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-ffp-contract=off>)
target_include_directories(hamilton INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# Options for hamilton's own targets (not exported): strict warnings, and no contraction of
# a*b+c into FMA, so that compile time and run time compute the same bits.
add_library(hamilton_project_options INTERFACE)
target_compile_options(hamilton_project_options INTERFACE
  -Wall -Wextra -Wpedantic -Werror -ffp-contract=off)
set(CMAKE_CXX_EXTENSIONS OFF)

# Install: headers, CMake package (SameMajorVersion), pkg-config
install(TARGETS hamilton EXPORT hamiltonTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hamiltonTargets NAMESPACE hamilton:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/hamilton)
configure_package_config_file(cmake/hamiltonConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hamiltonConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/hamilton)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hamiltonConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
configure_file(cmake/hamilton.pc.in ${PROJECT_BINARY_DIR}/hamilton.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/hamiltonConfig.cmake ${PROJECT_BINARY_DIR}/hamiltonConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/hamilton)
install(FILES ${PROJECT_BINARY_DIR}/hamilton.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

# hamilton_skip_or_fail(<option> <what> <package>...): <what> cannot be built, for want of the
# packages named. If the user asked for <option>, a configure error naming them all; if it was
# left at its default, one line of message, and the caller skips <what>. So a plain
# `cmake -S . -B build` works with only a compiler and CMake (proofs, examples and the tests that
# need no package are built), and scripts/test, which asks for everything, fails loudly.
function(hamilton_skip_or_fail option what)
  list(JOIN ARGN ", " missing)
  if(${option}_EXPLICIT)
    message(FATAL_ERROR "hamilton: ${option} is ON, but packages for the ${what} were not found: "
      "${missing}. Install them (scripts/test does, on Debian 12), point CMAKE_PREFIX_PATH at them, "
      "or configure with -D${option}=OFF.")
  endif()
  message(STATUS "hamilton: ${what} skipped (missing: ${missing}; scripts/test installs them)")
endfunction()

# hamilton_find_mpfr(<list>): finds MPFR and GMP (no CMake package: by hand), the oracle of the
# rotation tests and of the accuracy report, and appends to <list> the names of what is missing.
function(hamilton_find_mpfr list)
  find_library(HAMILTON_MPFR_LIBRARY mpfr)
  find_library(HAMILTON_GMP_LIBRARY gmp)
  find_path(HAMILTON_MPFR_INCLUDE mpfr.h)
  set(names ${${list}})
  if(NOT HAMILTON_MPFR_LIBRARY OR NOT HAMILTON_MPFR_INCLUDE)
    list(APPEND names MPFR)
  endif()
  if(NOT HAMILTON_GMP_LIBRARY)
    list(APPEND names GMP)
  endif()
  set(${list} ${names} PARENT_SCOPE)
endfunction()

if(HAMILTON_BUILD_TESTS OR HAMILTON_BUILD_PROOFS OR HAMILTON_BUILD_BENCH)
  enable_testing()
endif()
if(HAMILTON_BUILD_PROOFS)
  add_subdirectory(proofs)
endif()
if(HAMILTON_BUILD_TESTS)
  add_subdirectory(tests)  # also tests/math, tests/consumer and tests/warnings
endif()
if(HAMILTON_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HAMILTON_BUILD_BENCH)
  add_subdirectory(bench)
endif()
