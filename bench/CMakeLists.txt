# Benchmarks and the accuracy report of hamilton::math.
#   hamilton_accuracy --full      the README's accuracy table (MPFR; all 2^32 floats; tens of minutes)
#   hamilton_accuracy --sampled   a few seconds a function; the ctest math.accuracy_sampled
#   hamilton_speed                Google Benchmark against the C library, then a table
find_package(benchmark REQUIRED)
find_library(HAMILTON_MPFR_LIBRARY mpfr REQUIRED)
find_library(HAMILTON_GMP_LIBRARY gmp REQUIRED)
find_path(HAMILTON_MPFR_INCLUDE mpfr.h REQUIRED)
find_package(Threads REQUIRED)

# Measurements of an unoptimized build mean nothing: -O2 unless a build type says otherwise.
set(hamilton_bench_default_optimization "")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(hamilton_bench_default_optimization -O2)
endif()

add_executable(hamilton_accuracy accuracy.cpp)
target_include_directories(hamilton_accuracy PRIVATE ${HAMILTON_MPFR_INCLUDE})
target_link_libraries(hamilton_accuracy PRIVATE hamilton::hamilton hamilton_project_options
                      ${HAMILTON_MPFR_LIBRARY} ${HAMILTON_GMP_LIBRARY} Threads::Threads)
target_compile_options(hamilton_accuracy PRIVATE ${hamilton_bench_default_optimization})

add_test(NAME math.accuracy_sampled COMMAND hamilton_accuracy --sampled)
set_tests_properties(math.accuracy_sampled PROPERTIES TIMEOUT 900)

add_executable(hamilton_speed speed.cpp)
target_link_libraries(hamilton_speed PRIVATE hamilton::hamilton hamilton_project_options benchmark::benchmark)
target_compile_options(hamilton_speed PRIVATE ${hamilton_bench_default_optimization})
