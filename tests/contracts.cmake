# Included from tests/CMakeLists.txt. The tests whose handler counts and returns need the
# OBSERVE mode; the others run in the mode the build gives (RelWithDebInfo defines NDEBUG, so
# IGNORE), except where a test names its own.
target_compile_definitions(hamilton_test_preconditions PRIVATE HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_OBSERVE)
target_compile_definitions(hamilton_test_cgal PRIVATE HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_OBSERVE)

# A throwing handler, in ENFORCE mode (exceptions on, as the tests are)
add_executable(hamilton_test_throwing_handler contracts/throwing_handler.cpp)
target_link_libraries(hamilton_test_throwing_handler PRIVATE hamilton::hamilton hamilton_project_options Catch2::Catch2WithMain)
target_compile_definitions(hamilton_test_throwing_handler PRIVATE HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_ENFORCE)
catch_discover_tests(hamilton_test_throwing_handler TEST_PREFIX "contracts.")

# What each mode does at run time: modes.cpp built once a mode (and twice with the default
# mode, with and without NDEBUG), run by run_mode.cmake.
#   mode name     definitions                                          expects
set(hamilton_contract_modes
  "enforce|HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_ENFORCE|enforce"
  "observe|HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_OBSERVE|observe"
  "quick_enforce|HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_QUICK_ENFORCE|quick"
  "ignore|HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_IGNORE|ignore"
  "default_debug|HAMILTON_TEST_NO_NDEBUG|enforce"
  "default_ndebug|NDEBUG|ignore")
# case  message on stderr (enforce, observe)  result after the call returns (observe, ignore)
set(hamilton_contract_cases
  "rotate|hamilton: rotate: q is not a unit quaternion: .q.\\^2 = 2.25 \\(rotation.hpp:[0-9]+|returned 1 0 0"
  "inverse|hamilton: inverse: the quaternion is zero \\(quaternion.hpp|returned -?nan -?nan -?nan -?nan"
  "rational|hamilton: rational: the result does not fit in 64 bits|returned 0/1")
foreach(mode IN LISTS hamilton_contract_modes)
  string(REPLACE "|" ";" mode "${mode}")
  list(GET mode 0 name)
  list(GET mode 1 definition)
  list(GET mode 2 expect)
  add_executable(hamilton_contract_${name} contracts/modes.cpp)
  target_link_libraries(hamilton_contract_${name} PRIVATE hamilton::hamilton hamilton_project_options)
  if(definition STREQUAL "HAMILTON_TEST_NO_NDEBUG")
    target_compile_options(hamilton_contract_${name} PRIVATE -UNDEBUG)
  else()
    target_compile_options(hamilton_contract_${name} PRIVATE -UNDEBUG -D${definition})
  endif()
  foreach(c IN LISTS hamilton_contract_cases)
    string(REPLACE "|" ";" c "${c}")
    list(GET c 0 case)
    list(GET c 1 message)
    list(GET c 2 result)
    if(expect STREQUAL "ignore" AND case STREQUAL "inverse")
      set(result "returned -?nan -?nan -?nan -?nan")  # 0/0, the formula unchecked
    endif()
    add_test(NAME contracts.${name}.${case}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hamilton_contract_${name}> -DCASE=${case} -DMODE=${expect}
                     "-DMESSAGE=${message}" "-DRESULT=${result}" -P ${CMAKE_CURRENT_SOURCE_DIR}/contracts/run_mode.cmake)
  endforeach()
endforeach()

# In IGNORE mode a check costs nothing: the checked functions compile to the unchecked code.
# (g++ would fold two identical functions into one, -fipa-icf, leaving nothing to compare.)
set(hamilton_same_code_flags "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(hamilton_same_code_flags -fno-ipa-icf)
endif()
add_test(NAME contracts.ignore_costs_nothing
         COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}/include
                 "-DFLAGS=${hamilton_same_code_flags}"
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/contracts/ignore_costs_nothing.cpp
                 -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/ignore_costs_nothing.s
                 -DNAMES=rotate,rotate_all,to_matrix,normalize,inverse,divide
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/contracts/same_code.cmake)

# A multiprecision floating type (Boost.Multiprecision, header-only; Debian's libboost-dev comes
# with libcgal-dev) is floating, not exact. OBSERVE: the test counts handler calls.
find_package(Boost 1.74 QUIET)
if(Boost_FOUND)
  hamilton_add_property_test(hamilton_test_multiprecision multiprecision.cpp LIBRARIES Boost::headers)
  target_compile_definitions(hamilton_test_multiprecision PRIVATE HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_OBSERVE)
else()
  message(STATUS "hamilton: the multiprecision test is skipped (missing: Boost headers)")
endif()
