# The examples: programs that use hamilton and the standard library only.
# Each one is also a ctest test (when testing is on), and is listed for scripts/demo in
# examples.list, one line a program: name <TAB> executable <TAB> file it writes (or nothing).
# A program that writes a file takes the file's path as its first argument.

set(hamilton_examples "")
get_property(hamilton_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)

# hamilton_add_example(name [WRITES file]): the program name.cpp, target hamilton_example_<name>.
function(hamilton_add_example name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "WRITES" "")
  set(target hamilton_example_${name})
  add_executable(${target} ${name}.cpp)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_link_libraries(${target} PRIVATE hamilton::hamilton hamilton_project_options)
  if(arg_WRITES)
    add_test(NAME example.${name} COMMAND ${target} ${CMAKE_CURRENT_BINARY_DIR}/${arg_WRITES})
  else()
    add_test(NAME example.${name} COMMAND ${target})
  endif()
  set(hamilton_examples "${hamilton_examples}${name}\t$<TARGET_FILE:${target}>\t${arg_WRITES}\n" PARENT_SCOPE)
endfunction()

hamilton_add_example(exact_rotation)
hamilton_add_example(complex_plane WRITES complex_plane.svg)
hamilton_add_example(rotate_box WRITES rotate_box.svg)
hamilton_add_example(slerp_poses WRITES slerp_poses.svg)
hamilton_add_example(rotation_table WRITES rotation_table.h)

if(hamilton_multi_config)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/examples-$<CONFIG>.list CONTENT "${hamilton_examples}")
else()
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/examples.list CONTENT "${hamilton_examples}")
endif()
