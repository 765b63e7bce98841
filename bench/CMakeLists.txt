# Benchmarks and the accuracy report of hamilton::math.
#   hamilton_accuracy --full      the README's accuracy table (MPFR; all 2^32 floats; tens of minutes)
#   hamilton_accuracy --sampled   a few seconds a function; the ctest math.accuracy_sampled
#   hamilton_speed                Google Benchmark against the C library, then a table
# hamilton_accuracy needs MPFR, GMP and threads, hamilton_speed Google Benchmark: each is built
# when its packages are found (see hamilton_skip_or_fail in the top CMakeLists.txt).
find_package(benchmark QUIET)
find_package(Threads QUIET)
set(missing_accuracy "")
hamilton_find_mpfr(missing_accuracy)
if(NOT Threads_FOUND)
  list(APPEND missing_accuracy Threads)
endif()
set(missing_speed "")
if(NOT benchmark_FOUND)
  list(APPEND missing_speed "Google Benchmark")
endif()
if(missing_accuracy AND missing_speed)
  hamilton_skip_or_fail(HAMILTON_BUILD_BENCH "benchmarks and the accuracy report" ${missing_speed} ${missing_accuracy})
elseif(missing_accuracy)
  hamilton_skip_or_fail(HAMILTON_BUILD_BENCH "accuracy report (hamilton_accuracy)" ${missing_accuracy})
elseif(missing_speed)
  hamilton_skip_or_fail(HAMILTON_BUILD_BENCH "benchmarks (hamilton_speed)" ${missing_speed})
endif()

# Measurements of an unoptimized build mean nothing: -O2 unless a build type says otherwise.
set(hamilton_bench_default_optimization "")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(hamilton_bench_default_optimization -O2)
endif()

if(NOT missing_accuracy)
  add_executable(hamilton_accuracy accuracy.cpp)
  target_include_directories(hamilton_accuracy PRIVATE ${HAMILTON_MPFR_INCLUDE})
  target_link_libraries(hamilton_accuracy PRIVATE hamilton::hamilton hamilton_project_options
                        ${HAMILTON_MPFR_LIBRARY} ${HAMILTON_GMP_LIBRARY} Threads::Threads)
  target_compile_options(hamilton_accuracy PRIVATE ${hamilton_bench_default_optimization})

  add_test(NAME math.accuracy_sampled COMMAND hamilton_accuracy --sampled)
  set_tests_properties(math.accuracy_sampled PROPERTIES TIMEOUT 900)
endif()

if(NOT missing_speed)
  add_executable(hamilton_speed speed.cpp)
  target_link_libraries(hamilton_speed PRIVATE hamilton::hamilton hamilton_project_options benchmark::benchmark)
  target_compile_options(hamilton_speed PRIVATE ${hamilton_bench_default_optimization})
endif()

# What a precondition check costs: the same loops in IGNORE and ENFORCE mode and unchecked, each
# mode a shared library of its own with hidden symbols, so that no inline function of one mode
# stands in for another's.
if(NOT missing_speed)
  foreach(mode ignore enforce unchecked)
    add_library(hamilton_contract_loops_${mode} SHARED contracts/loops_${mode}.cpp)
    target_link_libraries(hamilton_contract_loops_${mode} PRIVATE hamilton::hamilton hamilton_project_options)
    target_compile_options(hamilton_contract_loops_${mode} PRIVATE ${hamilton_bench_default_optimization})
    set_target_properties(hamilton_contract_loops_${mode} PROPERTIES CXX_VISIBILITY_PRESET hidden
                          VISIBILITY_INLINES_HIDDEN ON)
  endforeach()
  add_executable(hamilton_contract_speed contracts/main.cpp)
  target_link_libraries(hamilton_contract_speed PRIVATE hamilton::hamilton hamilton_project_options benchmark::benchmark
                        hamilton_contract_loops_ignore hamilton_contract_loops_enforce hamilton_contract_loops_unchecked)
  target_compile_options(hamilton_contract_speed PRIVATE ${hamilton_bench_default_optimization})
endif()
