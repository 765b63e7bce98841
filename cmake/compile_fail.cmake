# Runs one compile-fail check: compiles SOURCE with COMPILER and passes when the compilation
# fails with a diagnostic matching the source's `// expect: <regex>` line, or, for a source
# whose line reads `// expect: compiles`, when it compiles (the harness's sanity check).
# A line `// std: c++17` compiles with that standard instead of C++20; the first error must
# then match, and the compiler must stop there (at most one further, fatal, error).
# cmake -DCOMPILER=c++ -DINCLUDE=dir -DSOURCE=file.cpp -P compile_fail.cmake
file(STRINGS "${SOURCE}" expect_line REGEX "^// expect: " LIMIT_COUNT 1)
if(NOT expect_line)
  message(FATAL_ERROR "${SOURCE} has no `// expect: <regex>` line")
endif()
string(REGEX REPLACE "^// expect: " "" expected "${expect_line}")

set(standard c++20)
file(STRINGS "${SOURCE}" std_line REGEX "^// std: " LIMIT_COUNT 1)
if(std_line)
  string(REGEX REPLACE "^// std: " "" standard "${std_line}")
endif()

execute_process(
  COMMAND "${COMPILER}" -std=${standard} -fsyntax-only "-I${INCLUDE}" "${SOURCE}"
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)

if(expected STREQUAL "compiles")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "expected ${SOURCE} to compile, but it failed:\n${output}")
  endif()
  message(STATUS "compiles, as expected")
elseif(result EQUAL 0)
  message(FATAL_ERROR "expected ${SOURCE} to fail to compile (matching `${expected}`), but it compiled")
elseif(NOT output MATCHES "${expected}")
  message(FATAL_ERROR "${SOURCE} failed to compile, but no diagnostic matched `${expected}`:\n${output}")
elseif(std_line)
  string(REGEX MATCHALL "[^\n]*error:[^\n]*" errors "${output}")
  list(LENGTH errors count)
  list(GET errors 0 first)
  if(NOT first MATCHES "${expected}" OR count GREATER 2)
    message(FATAL_ERROR "${SOURCE}: the first of ${count} errors does not match `${expected}`, or more followed:\n${output}")
  endif()
  message(STATUS "stops at the first error, as expected: ${first}")
else()
  message(STATUS "fails to compile, as expected, with a diagnostic matching `${expected}`")
endif()
