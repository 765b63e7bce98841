# Property tests: Catch2 + RapidCheck, with Eigen, CGAL's exact kernels, MPFR and exact integer
# arithmetic as oracles. The packages are found here only: a user of the headers needs none.
# Every TEST_CASE is one property and becomes one ctest test (catch_discover_tests). The number
# of cases comes from RC_PARAMS in the environment (scripts/test exports max_success=1000);
# no ENVIRONMENT property is set here, since it would override the caller's.
# Also here: math/ (the same-bits tests, which need Catch2), and consumer/ and warnings/, which
# need nothing but the compiler and are always built.

# The packages, found quietly: what is missing is said below, in one line
find_package(Catch2 2 QUIET)
find_package(rapidcheck QUIET)
find_package(Eigen3 3.4 QUIET NO_MODULE)
# (in the cache: CGAL reads it at the end of the configure, in the top directory)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE CACHE INTERNAL "the tests need no optimized CGAL")
find_package(CGAL QUIET)
set(missing "")
if(NOT Catch2_FOUND)
  list(APPEND missing "Catch2 v2")
endif()
if(NOT rapidcheck_FOUND)
  list(APPEND missing rapidcheck)
elseif(NOT TARGET rapidcheck_catch)
  list(APPEND missing "rapidcheck's Catch support")
endif()
if(NOT Eigen3_FOUND)
  list(APPEND missing "Eigen3 3.4")
endif()
if(NOT CGAL_FOUND)
  list(APPEND missing CGAL)
endif()
hamilton_find_mpfr(missing)  # MPFR, the high-precision oracle of rotations.cpp

add_subdirectory(consumer)
add_subdirectory(warnings)

# The compile-time rotation table as a firmware build takes it (needs no package): the example
# examples/rotation_table, run at build time, writes it as a C header; rotation_table_header.cpp
# includes that header and checks, at run time, that it holds the bits of the same calls made at
# run time (rotation_table.header_same_bits); and the header compiles as C99, -pedantic-errors
# (rotation_table.header_is_c99; with this build's compiler, as -x c).
if(HAMILTON_BUILD_EXAMPLES)
  set(hamilton_table_dir ${CMAKE_CURRENT_BINARY_DIR}/rotation_table)
  add_custom_command(OUTPUT ${hamilton_table_dir}/rotation_table.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${hamilton_table_dir}
    COMMAND hamilton_example_rotation_table ${hamilton_table_dir}/rotation_table.h
    DEPENDS hamilton_example_rotation_table
    COMMENT "examples/rotation_table: writing the table as a C header" VERBATIM)
  add_executable(hamilton_test_rotation_table_header rotation_table_header.cpp ${hamilton_table_dir}/rotation_table.h)
  target_include_directories(hamilton_test_rotation_table_header PRIVATE ${hamilton_table_dir})
  target_link_libraries(hamilton_test_rotation_table_header PRIVATE hamilton::hamilton hamilton_project_options)
  add_test(NAME rotation_table.header_same_bits COMMAND hamilton_test_rotation_table_header)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # The header as the main file: Clang's -Wunused-const-variable, which only looks at the main
    # file, would otherwise take its unused tables for an error
    add_test(NAME rotation_table.header_is_c99
      COMMAND ${CMAKE_CXX_COMPILER} -x c -std=c99 -pedantic-errors -Wall -Wextra -Werror -Wno-unused-const-variable
        -fsyntax-only ${hamilton_table_dir}/rotation_table.h)
  endif()
endif()
if(missing)
  if(Catch2_FOUND)
    hamilton_skip_or_fail(HAMILTON_BUILD_TESTS "property tests" ${missing})
  else()
    hamilton_skip_or_fail(HAMILTON_BUILD_TESTS "property and same-bits tests" ${missing})
  endif()
endif()
if(Catch2_FOUND)
  add_subdirectory(math)
endif()
if(missing)
  return()
endif()

include(Catch)

# hamilton_add_property_test(name source... LIBRARIES lib...)
function(hamilton_add_property_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBRARIES")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE hamilton::hamilton hamilton_project_options
                        rapidcheck rapidcheck_catch Catch2::Catch2WithMain ${arg_LIBRARIES})
  catch_discover_tests(${name})
endfunction()

# One translation unit each; CGAL's is the slow one, so there is only one.
hamilton_add_property_test(hamilton_test_eigen eigen.cpp LIBRARIES Eigen3::Eigen)
hamilton_add_property_test(hamilton_test_cgal cgal.cpp LIBRARIES CGAL::CGAL)
hamilton_add_property_test(hamilton_test_integer integer.cpp)
hamilton_add_property_test(hamilton_test_preconditions preconditions.cpp)

# The rotation toolkit (from_two_vectors, rotation vectors, swing_twist) against long double and Eigen
hamilton_add_property_test(hamilton_test_toolkit toolkit.cpp LIBRARIES Eigen3::Eigen)
# ... and against SciPy's Rotation: committed test vectors (scripts/scipy_test_vectors.py wrote them)
# mean and align_vectors against Eigen's eigensolver and SVD in long double
hamilton_add_property_test(hamilton_test_attitude attitude.cpp LIBRARIES Eigen3::Eigen)
hamilton_add_property_test(hamilton_test_scipy scipy.cpp)
target_compile_definitions(hamilton_test_scipy PRIVATE HAMILTON_SCIPY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/scipy_rotations.txt")

# MPFR and GMP as one target
add_library(hamilton_test_mpfr INTERFACE)
target_include_directories(hamilton_test_mpfr INTERFACE ${HAMILTON_MPFR_INCLUDE})
target_link_libraries(hamilton_test_mpfr INTERFACE ${HAMILTON_MPFR_LIBRARY} ${HAMILTON_GMP_LIBRARY})

# Axis-angle, rotation, normalize and slerp against Eigen and MPFR: one translation unit.
hamilton_add_property_test(hamilton_test_rotations rotations.cpp LIBRARIES Eigen3::Eigen hamilton_test_mpfr)

# The precondition modes, the contract tests, division (tests/contracts.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/contracts.cmake)
