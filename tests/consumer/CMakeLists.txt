# Consumer tests: hamilton as its users get it. Each one configures, builds and runs a small
# standalone project with this build's compiler and generator, all inside this build's tree:
#   consumer.install           installs this build afresh into prefix/ (the fixture of the next three)
#   consumer.find_package      find_package(hamilton 0.1 REQUIRED) from that prefix; i * j == k
#   consumer.version           SameMajorVersion: <major>.0 finds the install, <major + 1>.0 does not
#   consumer.pkg_config        hamilton.pc gives -I to hamilton.hpp; a program built with it runs
#                              (skipped when there is no pkg-config)
#   consumer.add_subdirectory  hamilton as a subproject: every HAMILTON_BUILD_* option is OFF
#   consumer.same_bits         the same-bits tests (tests/math/same_bits_*.cpp: math functions and
#                              rotation tables) through find_package, built with -march=native and
#                              no -ffp-contract of their own (and -mfma where that gives no FMA)
#   consumer.same_bits_pkg_config  the same through hamilton.pc, with -O3 -march=native
#                              (both skipped without Catch2; see same_bits/CMakeLists.txt)

if(CMAKE_CROSSCOMPILING)
  message(STATUS "hamilton: consumer tests skipped (they run host programs; this build cross-compiles)")
  return()
endif()

set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
math(EXPR next_major "${PROJECT_VERSION_MAJOR} + 1")

# What every nested project shares with this build
set(consumer_common
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DGENERATOR=${CMAKE_GENERATOR}
  -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
  -DCONFIG=$<CONFIG>
  -DCTEST_COMMAND=${CMAKE_CTEST_COMMAND})

# hamilton_consumer_test(name SOURCE dir [RUN] [NEEDS_INSTALL] [ARGS -Dvar=value...]): run_project.cmake
# on SOURCE dir; RUN runs its tests, NEEDS_INSTALL waits for consumer.install.
function(hamilton_consumer_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "RUN;NEEDS_INSTALL" "SOURCE" "ARGS")
  add_test(NAME consumer.${name}
    COMMAND ${CMAKE_COMMAND} ${consumer_common}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/${arg_SOURCE}
      -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}
      -DRUN=${arg_RUN} ${arg_ARGS}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_project.cmake)
  set_tests_properties(consumer.${name} PROPERTIES LABELS consumer TIMEOUT 600)
  if(arg_NEEDS_INSTALL)
    set_tests_properties(consumer.${name} PROPERTIES FIXTURES_REQUIRED hamilton_installed)
  endif()
endfunction()

add_test(NAME consumer.install
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix} -DCONFIG=$<CONFIG>
    -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
set_tests_properties(consumer.install PROPERTIES LABELS consumer FIXTURES_SETUP hamilton_installed)

hamilton_consumer_test(find_package SOURCE find_package RUN NEEDS_INSTALL
  ARGS -DCMAKE_PREFIX_PATH=${prefix} -DHAMILTON_EXPECTED_DIR=${prefix}/${CMAKE_INSTALL_DATADIR}/cmake/hamilton)

hamilton_consumer_test(version SOURCE version NEEDS_INSTALL
  ARGS -DCMAKE_PREFIX_PATH=${prefix} -DHAMILTON_INSTALLED_VERSION=${PROJECT_VERSION}
       -DHAMILTON_SAME_MAJOR_VERSION=${PROJECT_VERSION_MAJOR}.0 -DHAMILTON_OTHER_MAJOR_VERSION=${next_major}.0)

add_test(NAME consumer.pkg_config
  COMMAND ${CMAKE_COMMAND}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DPREFIX=${prefix} -DDATADIR=${CMAKE_INSTALL_DATADIR}
    -DVERSION=${PROJECT_VERSION} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/find_package/main.cpp
    -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/pkg_config
    -P ${CMAKE_CURRENT_SOURCE_DIR}/pkg_config.cmake)
set_tests_properties(consumer.pkg_config PROPERTIES LABELS consumer FIXTURES_REQUIRED hamilton_installed
  SKIP_REGULAR_EXPRESSION "SKIPPED: no pkg-config")

hamilton_consumer_test(add_subdirectory SOURCE add_subdirectory RUN
  ARGS -DHAMILTON_SOURCE_DIR=${PROJECT_SOURCE_DIR})

# The user's flags of the same-bits builds: -march=native where the compiler takes it (GCC and
# Clang, on x86-64 and AArch64), which gives a target with FMA on most machines of today
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native HAMILTON_MARCH_NATIVE_WORKS)
if(HAMILTON_MARCH_NATIVE_WORKS)
  set(native -march=native)
else()
  set(native "")
  message(STATUS "hamilton: ${CMAKE_CXX_COMPILER} does not take -march=native; consumer.same_bits* use its defaults")
endif()
hamilton_consumer_test(same_bits SOURCE same_bits RUN NEEDS_INSTALL
  ARGS -DCMAKE_PREFIX_PATH=${prefix} -DHAMILTON_EXPECTED_DIR=${prefix}/${CMAKE_INSTALL_DATADIR}/cmake/hamilton
       -DHAMILTON_USER_FLAGS=${native})
hamilton_consumer_test(same_bits_pkg_config SOURCE same_bits RUN NEEDS_INSTALL
  ARGS -DCMAKE_PREFIX_PATH=${prefix} -DHAMILTON_VIA=pkg-config -DHAMILTON_EXPECTED_PREFIX=${prefix}
       "-DHAMILTON_USER_FLAGS=-O3 ${native}")
# Each builds the same-bits tests, one file at a time: some 100 s of GCC 12, minutes on a busy machine
set_tests_properties(consumer.same_bits consumer.same_bits_pkg_config PROPERTIES
  SKIP_REGULAR_EXPRESSION "SKIPPED: no " TIMEOUT 1500)
