# A user of the installed hamilton: find_package, then link hamilton::hamilton. No C++ standard
# is set here: hamilton::hamilton brings C++20 with it.
cmake_minimum_required(VERSION 3.21)
project(hamilton_find_package_consumer LANGUAGES CXX)

find_package(hamilton 0.1 REQUIRED)
message(STATUS "found hamilton ${hamilton_VERSION} in ${hamilton_DIR}")

# The consumer test passes the directory it installed to, so that no other hamilton is taken.
if(DEFINED HAMILTON_EXPECTED_DIR)
  file(REAL_PATH "${hamilton_DIR}" found)
  file(REAL_PATH "${HAMILTON_EXPECTED_DIR}" expected)
  if(NOT found STREQUAL expected)
    message(FATAL_ERROR "found hamilton in ${found}, expected ${expected}")
  endif()
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hamilton::hamilton)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
endif()

enable_testing()
add_test(NAME i_times_j_is_k COMMAND consumer)
