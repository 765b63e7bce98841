# install.cmake: installs the hamilton build BUILD_DIR afresh into PREFIX and checks that the
# package files are where find_package and pkg-config look, and name no build or source path.
#   cmake -DBUILD_DIR=... -DPREFIX=... -DINCLUDEDIR=include -DDATADIR=share -DSOURCE_DIR=...
#         [-DCONFIG=...] -P install.cmake
cmake_minimum_required(VERSION 3.21)

file(REMOVE_RECURSE ${PREFIX})
set(install ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
if(CONFIG)
  list(APPEND install --config ${CONFIG})
endif()
execute_process(COMMAND ${install} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${status})")
endif()

set(missing "")
foreach(file
    ${INCLUDEDIR}/hamilton.hpp
    ${INCLUDEDIR}/hamilton/quaternion.hpp
    ${DATADIR}/cmake/hamilton/hamiltonConfig.cmake
    ${DATADIR}/cmake/hamilton/hamiltonConfigVersion.cmake
    ${DATADIR}/cmake/hamilton/hamiltonTargets.cmake
    ${DATADIR}/pkgconfig/hamilton.pc)
  if(NOT EXISTS ${PREFIX}/${file})
    list(APPEND missing ${file})
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "not installed: ${missing}")
endif()

# A relocatable package: the installed CMake and pkg-config files name no path of this machine.
file(GLOB_RECURSE package_files ${PREFIX}/${DATADIR}/*)
foreach(file IN LISTS package_files)
  file(READ ${file} content)
  foreach(path ${BUILD_DIR} ${SOURCE_DIR} ${PREFIX})
    string(FIND "${content}" "${path}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} names ${path}: the installed package is not relocatable")
    endif()
  endforeach()
endforeach()
message(STATUS "installed into ${PREFIX}")
