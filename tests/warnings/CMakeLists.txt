# The strict-warnings test: every public header, included with -I (as pkg-config gives it) into a
# strict user build and instantiated over float, double, int and rational, compiles without a
# warning under -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
# -Wdouble-promotion -Wold-style-cast -Wcast-qual -Wundef -Werror (strict_warnings.cmake), with
# this build's compiler (scripts/test: GCC 12 and Clang 16). Needs no package.
#   warnings.strict_<run>   all_headers.cpp, unoptimized and at -O2 (some warnings come only from
#                           the optimizer), in each contract mode (the default ENFORCE, IGNORE
#                           under NDEBUG, OBSERVE, QUICK_ENFORCE) and freestanding (firmware)
#   warnings.every_header   all_headers.cpp includes every public header
#   warnings.sanity         sanity.cpp, which warns once for each flag, fails: the flags are in force

set(script ${CMAKE_CURRENT_SOURCE_DIR}/strict_warnings.cmake)
set(common -DCOMPILER=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}/include)

set(runs "O0|-O0" "O2|-O2" "O2_NDEBUG|-O2 -DNDEBUG"
  "O2_observe|-O2 -DHAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_OBSERVE"
  "O2_quick_enforce|-O2 -DHAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_QUICK_ENFORCE"
  "O2_freestanding|-O2 -ffreestanding")
set(tests warnings.every_header warnings.sanity)
foreach(run IN LISTS runs)
  string(REPLACE "|" ";" run "${run}")
  list(GET run 0 name)
  list(GET run 1 options)
  add_test(NAME warnings.strict_${name}
    COMMAND ${CMAKE_COMMAND} ${common} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/all_headers.cpp
      -DOBJECT=${CMAKE_CURRENT_BINARY_DIR}/all_headers_${name}.o "-DOPTIONS=${options}" -P ${script})
  list(APPEND tests warnings.strict_${name})
endforeach()
add_test(NAME warnings.every_header
  COMMAND ${CMAKE_COMMAND} ${common} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/all_headers.cpp -DCOVERAGE=ON -P ${script})
add_test(NAME warnings.sanity
  COMMAND ${CMAKE_COMMAND} ${common} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/sanity.cpp
    -DOBJECT=${CMAKE_CURRENT_BINARY_DIR}/sanity.o -P ${script})
set_tests_properties(${tests} PROPERTIES LABELS warnings TIMEOUT 600)
