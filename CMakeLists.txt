cmake_minimum_required(VERSION 3.21)
project(hamilton VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only constexpr quaternions and complex numbers for C++20")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(HAMILTON_BUILD_TESTS "Build the Catch2/RapidCheck tests (needs Catch2, RapidCheck, Eigen, CGAL, MPFR)" ${PROJECT_IS_TOP_LEVEL})
option(HAMILTON_BUILD_PROOFS "Build the static_assert proofs and the compile-fail checks" ${PROJECT_IS_TOP_LEVEL})
option(HAMILTON_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(HAMILTON_BUILD_BENCH "Build the benchmarks and the accuracy report (needs Google Benchmark, MPFR)" ${PROJECT_IS_TOP_LEVEL})

# The library: headers only
add_library(hamilton INTERFACE)
add_library(hamilton::hamilton ALIAS hamilton)
target_compile_features(hamilton INTERFACE cxx_std_20)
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

if(HAMILTON_BUILD_TESTS OR HAMILTON_BUILD_PROOFS OR HAMILTON_BUILD_BENCH)
  enable_testing()
endif()
if(HAMILTON_BUILD_PROOFS)
  add_subdirectory(proofs)
endif()
if(HAMILTON_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(tests/consumer)
  add_subdirectory(tests/math)
endif()
if(HAMILTON_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HAMILTON_BUILD_BENCH)
  add_subdirectory(bench)
endif()
