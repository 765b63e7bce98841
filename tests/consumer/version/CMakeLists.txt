# The installed version file follows SameMajorVersion: find_package accepts a request for the
# installed major version (HAMILTON_SAME_MAJOR_VERSION, e.g. 0.0 for 0.1.0) and rejects one for
# another major (HAMILTON_OTHER_MAJOR_VERSION, e.g. 1.0), though it sees the installed one.
cmake_minimum_required(VERSION 3.21)
project(hamilton_version_consumer LANGUAGES NONE)

foreach(required HAMILTON_INSTALLED_VERSION HAMILTON_SAME_MAJOR_VERSION HAMILTON_OTHER_MAJOR_VERSION)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "-D${required}=... is required")
  endif()
endforeach()

find_package(hamilton ${HAMILTON_SAME_MAJOR_VERSION} QUIET)
if(NOT hamilton_FOUND OR NOT hamilton_VERSION VERSION_EQUAL HAMILTON_INSTALLED_VERSION)
  message(FATAL_ERROR "find_package(hamilton ${HAMILTON_SAME_MAJOR_VERSION}) did not accept the installed "
                      "${HAMILTON_INSTALLED_VERSION} (considered: ${hamilton_CONSIDERED_CONFIGS} ${hamilton_CONSIDERED_VERSIONS})")
endif()
message(STATUS "find_package(hamilton ${HAMILTON_SAME_MAJOR_VERSION}) accepted ${hamilton_VERSION}, as it should")

unset(hamilton_DIR CACHE)
find_package(hamilton ${HAMILTON_OTHER_MAJOR_VERSION} QUIET)
if(hamilton_FOUND)
  message(FATAL_ERROR "find_package(hamilton ${HAMILTON_OTHER_MAJOR_VERSION}) accepted ${hamilton_VERSION} in ${hamilton_DIR}")
endif()
if(NOT HAMILTON_INSTALLED_VERSION IN_LIST hamilton_CONSIDERED_VERSIONS)
  message(FATAL_ERROR "find_package(hamilton ${HAMILTON_OTHER_MAJOR_VERSION}) did not see the installed "
                      "${HAMILTON_INSTALLED_VERSION} (considered: ${hamilton_CONSIDERED_CONFIGS} ${hamilton_CONSIDERED_VERSIONS})")
endif()
message(STATUS "find_package(hamilton ${HAMILTON_OTHER_MAJOR_VERSION}) rejected ${hamilton_CONSIDERED_VERSIONS}, as it should")
