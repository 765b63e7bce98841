# Property tests: Catch2 + RapidCheck, with Eigen, CGAL's exact kernels, MPFR and exact integer
# arithmetic as oracles. The packages are found here only: a user of the headers needs none.
# Every TEST_CASE is one property and becomes one ctest test (catch_discover_tests). The number
# of cases comes from RC_PARAMS in the environment (scripts/test exports max_success=1000);
# no ENVIRONMENT property is set here, since it would override the caller's.

find_package(Catch2 REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)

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

# MPFR (the high-precision oracle of rotations.cpp) has no CMake package: found by hand.
find_library(HAMILTON_MPFR_LIBRARY mpfr REQUIRED)
find_library(HAMILTON_GMP_LIBRARY gmp REQUIRED)
find_path(HAMILTON_MPFR_INCLUDE mpfr.h REQUIRED)
add_library(hamilton_test_mpfr INTERFACE)
target_include_directories(hamilton_test_mpfr INTERFACE ${HAMILTON_MPFR_INCLUDE})
target_link_libraries(hamilton_test_mpfr INTERFACE ${HAMILTON_MPFR_LIBRARY} ${HAMILTON_GMP_LIBRARY})

# Axis-angle, rotation, normalize and slerp against Eigen and MPFR: one translation unit.
hamilton_add_property_test(hamilton_test_rotations rotations.cpp LIBRARIES Eigen3::Eigen hamilton_test_mpfr)
