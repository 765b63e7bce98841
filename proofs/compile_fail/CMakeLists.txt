# What must not compile. Each file names the diagnostic it must produce (`// expect: regex`);
# each is a ctest test that runs the compiler on it. The sanity pair proves the harness can
# tell a compiling file from a failing one.
file(GLOB checks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS checks)
  get_filename_component(name ${source} NAME_WE)
  add_test(NAME compile_fail.${name}
           COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}/include
                   -DSOURCE=${source} -P ${PROJECT_SOURCE_DIR}/cmake/compile_fail.cmake)
endforeach()
