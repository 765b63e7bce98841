# Runs one strict-warnings check: compiles SOURCE with COMPILER and exactly the flags of a strict
# user build (below), the headers included with -I so that none is exempt as a system header.
#   cmake -DCOMPILER=c++ -DINCLUDE=dir -DSOURCE=file.cpp -DOBJECT=file.o ["-DOPTIONS=-O2 -DNDEBUG"]
#         -P strict_warnings.cmake
# Passes when the compiler succeeds and prints nothing. For a source with `// expect: <regex>`
# lines (the sanity check) it passes instead when the compilation fails and every regex matches
# its diagnostics: the proof that these flags and -Werror are in force.
# With -DCOVERAGE=ON it checks instead that SOURCE includes every public header under INCLUDE
# (all but detail/), or names it on a `// not covered: hamilton/x.hpp (why)` line.
cmake_minimum_required(VERSION 3.21)

set(strict_flags -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion
                 -Wold-style-cast -Wcast-qual -Wundef -Werror)

foreach(required COMPILER INCLUDE SOURCE)
  if(NOT ${required})
    message(FATAL_ERROR "strict_warnings.cmake: -D${required}=... is required")
  endif()
endforeach()

if(COVERAGE)
  file(READ "${SOURCE}" text)
  file(GLOB_RECURSE headers RELATIVE "${INCLUDE}" "${INCLUDE}/*.hpp")
  set(uncovered "")
  foreach(header IN LISTS headers)
    if(header MATCHES "(^|/)detail/")
      continue()
    endif()
    string(REPLACE "." "\\." pattern "${header}")
    if(NOT text MATCHES "#include [<\"]${pattern}[>\"]" AND NOT text MATCHES "// not covered: ${pattern} ")
      list(APPEND uncovered ${header})
    endif()
  endforeach()
  if(uncovered)
    list(JOIN uncovered "\n  " shown)
    message(FATAL_ERROR "${SOURCE} does not include these public headers:\n  ${shown}\n"
      "Include each one (and instantiate its templates), or say why not on a "
      "`// not covered: <header> (why)` line.")
  endif()
  list(LENGTH headers count)
  message(STATUS "every public header is included (${count} headers under ${INCLUDE}, detail/ aside)")
  return()
endif()

if(NOT OBJECT)
  message(FATAL_ERROR "strict_warnings.cmake: -DOBJECT=... is required")
endif()
separate_arguments(options UNIX_COMMAND "${OPTIONS}")
set(command "${COMPILER}" -std=c++20 ${strict_flags} ${options} "-I${INCLUDE}" -c "${SOURCE}" -o "${OBJECT}")
list(JOIN command " " shown)
message(STATUS "${shown}")
file(REMOVE "${OBJECT}")
execute_process(COMMAND ${command} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)

file(STRINGS "${SOURCE}" expect_lines REGEX "^// expect: ")
if(expect_lines)
  if(result EQUAL 0)
    message(FATAL_ERROR "expected ${SOURCE} to fail under the strict flags, but it compiled:\n${output}")
  endif()
  set(unmatched "")
  foreach(line IN LISTS expect_lines)
    string(REGEX REPLACE "^// expect: " "" expected "${line}")
    if(NOT output MATCHES "${expected}")
      list(APPEND unmatched "${expected}")
    endif()
  endforeach()
  if(unmatched)
    message(FATAL_ERROR "${SOURCE} failed, but no diagnostic matched: ${unmatched}\n${output}")
  endif()
  list(LENGTH expect_lines count)
  message(STATUS "fails, as expected, with all ${count} expected diagnostics")
elseif(NOT result EQUAL 0 OR NOT output STREQUAL "")
  message(FATAL_ERROR "the strict-warnings build failed (${result}):\n${output}")
else()
  message(STATUS "no warning")
endif()
