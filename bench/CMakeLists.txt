# Benchmarks and the accuracy report of hamilton::math, and the peer benchmark.
#   hamilton_accuracy --full      the README's accuracy table (MPFR; all 2^32 floats; tens of minutes)
#   hamilton_accuracy --sampled   a few seconds a function; the ctest math.accuracy_sampled
#   hamilton_speed                Google Benchmark against the C library, then a table
#   hamilton_contract_speed       what a precondition check costs
#   hamilton_peers                hamilton against Eigen, GLM, Boost.Math and a hand-written struct
#                                 (bench/peers/; scripts/bench runs it in four configurations)
#   hamilton_peers --check        only its agreement check; the ctest bench.peers_agree
# hamilton_accuracy needs MPFR, GMP and threads, hamilton_speed Google Benchmark, hamilton_peers
# also Eigen 3.4, GLM and Boost: each is built when its packages are found (see
# hamilton_skip_or_fail in the top CMakeLists.txt).
find_package(benchmark QUIET)
find_package(Threads QUIET)
find_package(Eigen3 3.4 QUIET NO_MODULE)
find_package(glm QUIET)
find_package(Boost QUIET)
set(missing_accuracy "")
hamilton_find_mpfr(missing_accuracy)
if(NOT Threads_FOUND)
  list(APPEND missing_accuracy Threads)
endif()
set(missing_speed "")
if(NOT benchmark_FOUND)
  list(APPEND missing_speed "Google Benchmark")
endif()
set(missing_peers ${missing_speed})
if(NOT TARGET Eigen3::Eigen)
  list(APPEND missing_peers "Eigen 3.4")
endif()
if(NOT TARGET glm::glm)
  list(APPEND missing_peers GLM)
endif()
if(NOT TARGET Boost::headers)
  list(APPEND missing_peers Boost)
endif()
set(skipped "")
if(missing_speed)
  list(APPEND skipped "benchmarks (hamilton_speed, hamilton_contract_speed)")
endif()
if(missing_accuracy)
  list(APPEND skipped "accuracy report (hamilton_accuracy)")
endif()
if(missing_peers)
  list(APPEND skipped "peer benchmark (hamilton_peers)")
endif()
if(skipped)
  set(missing ${missing_speed} ${missing_accuracy} ${missing_peers})
  list(REMOVE_DUPLICATES missing)
  list(JOIN skipped " and the " what)
  hamilton_skip_or_fail(HAMILTON_BUILD_BENCH "${what}" ${missing})
endif()

# Measurements of an unoptimized build mean nothing: -O2 unless a build type or CMAKE_CXX_FLAGS
# says otherwise (scripts/bench passes its -O flags in CMAKE_CXX_FLAGS, with no build type).
set(hamilton_bench_default_optimization "")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES AND NOT CMAKE_CXX_FLAGS MATCHES "(^| )-O")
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

# hamilton against its peers (bench/peers/): each library's kernels in a translation unit of its
# own, all in one program and so all built with the same flags: the configuration's
# optimization, -std=c++20, -DNDEBUG (release: hamilton's default check mode is then IGNORE) and
# -ffp-contract=off (hamilton's target exports it; here every TU gets it). Our warning flags
# apply to our code; the peers' headers are system headers (imported targets, /usr/include), so
# their own warnings do not fail the build.
if(NOT missing_peers)
  add_executable(hamilton_peers peers/main.cpp peers/hamilton.cpp peers/eigen.cpp peers/glm.cpp peers/boost.cpp
                 peers/naive.cpp)
  target_link_libraries(hamilton_peers PRIVATE hamilton::hamilton hamilton_project_options benchmark::benchmark
                        Eigen3::Eigen glm::glm Boost::headers)
  target_compile_options(hamilton_peers PRIVATE ${hamilton_bench_default_optimization} -ffp-contract=off)
  target_compile_definitions(hamilton_peers PRIVATE NDEBUG)
  # The compiler and flags, printed with the table
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
  get_filename_component(compiler_name "${CMAKE_CXX_COMPILER}" NAME)
  set(peers_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}} ${hamilton_bench_default_optimization} -std=c++20 -DNDEBUG -ffp-contract=off")
  string(REGEX REPLACE "  +" " " peers_flags "${peers_flags}")
  string(STRIP "${peers_flags}" peers_flags)
  string(REPLACE "\"" "\\\"" peers_flags "${peers_flags}")
  set(peers_build "${compiler_name} (${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}) ${peers_flags}")
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/peers/peers_build.hpp
       CONTENT "// Generated by bench/CMakeLists.txt: the build of hamilton_peers\n#define HAMILTON_PEERS_BUILD \"@peers_build@\"\n"
       @ONLY)
  target_include_directories(hamilton_peers PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/peers)

  add_test(NAME bench.peers_agree COMMAND hamilton_peers --check)
  set_tests_properties(bench.peers_agree PROPERTIES TIMEOUT 300)
endif()
