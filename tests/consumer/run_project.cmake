# run_project.cmake: configures a standalone project afresh, builds it and (with RUN) runs its
# ctest tests, with the outer build's compiler and generator.
#   cmake -DSOURCE_DIR=... -DBINARY_DIR=... -DCXX_COMPILER=... -DGENERATOR=... [-DMAKE_PROGRAM=...]
#         [-DCONFIG=...] [-DCTEST_COMMAND=...] [-DRUN=TRUE] [-DCMAKE_PREFIX_PATH=...]
#         [-DHAMILTON_<anything>=...] -P run_project.cmake
# CMAKE_PREFIX_PATH and HAMILTON_* are passed on to the project's configure.
cmake_minimum_required(VERSION 3.21)

foreach(required SOURCE_DIR BINARY_DIR CXX_COMPILER GENERATOR)
  if(NOT ${required})
    message(FATAL_ERROR "run_project.cmake: -D${required}=... is required")
  endif()
endforeach()

function(run what)
  string(REPLACE ";" " " shown "${ARGN}")
  message(STATUS "${what}: ${shown}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}): ${shown}")
  endif()
endfunction()

set(configure -S ${SOURCE_DIR} -B ${BINARY_DIR} -G ${GENERATOR} --no-warn-unused-cli
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
if(MAKE_PROGRAM)
  list(APPEND configure -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
if(CONFIG)
  list(APPEND configure -DCMAKE_BUILD_TYPE=${CONFIG})
  set(build_config --config ${CONFIG})
  set(test_config -C ${CONFIG})
endif()
get_cmake_property(variables VARIABLES)
foreach(variable IN LISTS variables)
  if(variable MATCHES "^(CMAKE_PREFIX_PATH|HAMILTON_.+)$")
    list(APPEND configure "-D${variable}=${${variable}}")
  endif()
endforeach()

file(REMOVE_RECURSE ${BINARY_DIR})
run("configure" ${CMAKE_COMMAND} ${configure})
run("build" ${CMAKE_COMMAND} --build ${BINARY_DIR} ${build_config})
if(RUN)
  if(NOT CTEST_COMMAND)
    set(CTEST_COMMAND ctest)
  endif()
  run("run" ${CTEST_COMMAND} --test-dir ${BINARY_DIR} ${test_config} --output-on-failure --no-tests=error)
endif()
