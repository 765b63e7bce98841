# pkg_config.cmake: `pkg-config --cflags hamilton`, with PKG_CONFIG_PATH at the install, gives
# an -I that holds hamilton.hpp, --modversion gives VERSION, and SOURCE compiled with those
# flags alone (and -std=c++20) runs and returns 0. Prints "SKIPPED: no pkg-config" without one.
#   cmake -DCXX_COMPILER=... -DPREFIX=... -DDATADIR=share -DVERSION=... -DSOURCE=main.cpp
#         -DBINARY_DIR=... -P pkg_config.cmake
cmake_minimum_required(VERSION 3.21)

find_program(PKG_CONFIG NAMES pkg-config pkgconf)
if(NOT PKG_CONFIG)
  message("SKIPPED: no pkg-config on this machine")
  return()
endif()
set(ENV{PKG_CONFIG_PATH} ${PREFIX}/${DATADIR}/pkgconfig)

function(pkg_config out)
  execute_process(COMMAND ${PKG_CONFIG} ${ARGN} hamilton RESULT_VARIABLE status
                  OUTPUT_VARIABLE output OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "pkg-config ${ARGN} hamilton failed (${status}), PKG_CONFIG_PATH=$ENV{PKG_CONFIG_PATH}")
  endif()
  message(STATUS "pkg-config ${ARGN} hamilton: ${output}")
  set(${out} "${output}" PARENT_SCOPE)
endfunction()

pkg_config(version --modversion)
if(NOT version STREQUAL VERSION)
  message(FATAL_ERROR "hamilton.pc says version ${version}, the build is ${VERSION}")
endif()

pkg_config(cflags --cflags)
separate_arguments(flags UNIX_COMMAND "${cflags}")
set(found "")
foreach(flag IN LISTS flags)
  if(flag MATCHES "^-I(.+)$")
    set(directory ${CMAKE_MATCH_1})  # read apart: ${CMAKE_MATCH_1} in the same if() is the old one
    if(EXISTS ${directory}/hamilton.hpp)
      set(found ${directory})
    endif()
  endif()
endforeach()
if(NOT found)
  message(FATAL_ERROR "no -I in `${cflags}` holds hamilton.hpp")
endif()

file(REMOVE_RECURSE ${BINARY_DIR})
file(MAKE_DIRECTORY ${BINARY_DIR})
set(program ${BINARY_DIR}/pkg_config_consumer)
execute_process(COMMAND ${CXX_COMPILER} -std=c++20 ${flags} ${SOURCE} -o ${program} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "compiling ${SOURCE} with `${cflags}` failed (${status})")
endif()
execute_process(COMMAND ${program} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${program} returned ${status}")
endif()
message(STATUS "built and ran ${SOURCE} with `${cflags}`")
