# A user who vendors hamilton's source and adds it with add_subdirectory. As a subproject,
# hamilton builds nothing of its own (every HAMILTON_BUILD_* option defaults to OFF), so it needs
# none of the packages its tests and benchmarks use: finding them is disabled here to prove it.
cmake_minimum_required(VERSION 3.21)
project(hamilton_add_subdirectory_consumer LANGUAGES CXX)

foreach(package Catch2 rapidcheck Eigen3 CGAL benchmark MPFR GMP glm)
  set(CMAKE_DISABLE_FIND_PACKAGE_${package} TRUE)
endforeach()
add_subdirectory(${HAMILTON_SOURCE_DIR} hamilton)

get_cmake_property(cache_variables CACHE_VARIABLES)
list(FILTER cache_variables INCLUDE REGEX "^HAMILTON_BUILD_")
if(NOT cache_variables)
  message(FATAL_ERROR "hamilton defines no HAMILTON_BUILD_* option")
endif()
foreach(option IN LISTS cache_variables)
  if(${option})
    message(FATAL_ERROR "${option} is ${${option}} in a subproject; it should default to OFF")
  endif()
endforeach()
message(STATUS "as a subproject, hamilton's options are all OFF: ${cache_variables}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hamilton::hamilton)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
endif()

enable_testing()
add_test(NAME rotation_by_i COMMAND consumer)
