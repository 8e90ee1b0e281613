cmake_minimum_required(VERSION 3.25)
project(helmsman VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Pure-algorithm libraries build without any DDS package installed; services and
# contract tests need Fast DDS and Cyclone DDS.
option(HELMSMAN_DDS "Build the DDS layer, services and contract tests" ON)
option(HELMSMAN_TESTS "Build tests" ON)
option(HELMSMAN_BENCHMARKS "Build benchmarks" ON)
option(HELMSMAN_FUZZ "Build the libFuzzer targets (clang; preset fuzz)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/Warnings.cmake)
include(cmake/LinkCheck.cmake)
include(cmake/Cli.cmake)
include(cmake/Targets.cmake)

if(HELMSMAN_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The tools' JSON checker (helmsman_json_test) passes a right run and fails a wrong value,
  # a missing key and a wrong exit code.
  set(_json "{\"a\": 1.5, \"b\": true, \"c\": {\"d\": \"x\"}}")
  helmsman_json_test(json_check.passes COMMAND ${CMAKE_COMMAND} -E echo ${_json}
    CHECKS "a>1" "a<=1.5" "b==true" "c.d==x")
  helmsman_json_test(json_check.wrong_value COMMAND ${CMAKE_COMMAND} -E echo ${_json}
    CHECKS "a<1")
  helmsman_json_test(json_check.missing_key COMMAND ${CMAKE_COMMAND} -E echo ${_json}
    CHECKS "e==1")
  helmsman_json_test(json_check.wrong_exit_code COMMAND sh -c "echo '{\"a\": 1}' && exit 3"
    CHECKS "a==1")
  set_tests_properties(json_check.wrong_value json_check.missing_key json_check.wrong_exit_code
    PROPERTIES WILL_FAIL TRUE)
endif()
if(HELMSMAN_FUZZ)
  enable_testing()
endif()
if(HELMSMAN_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)

set(HELMSMAN_ONLY "" CACHE STRING
  "Developers shortcut: build only these libs/, tools/ and services/ folders (;-list); empty = all")
function(helmsman_selected name out)
  if(HELMSMAN_ONLY STREQUAL "" OR name IN_LIST HELMSMAN_ONLY)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

set(_dds_libs bus node)
set(_dds_tools ddscheck busbench status replay camera gwbench missiontool)
# Every pure library under libs/ is picked up on its own; each keeps its tests beside it.
file(GLOB _lib_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/libs/*)
list(SORT _lib_dirs)
foreach(_dir IN LISTS _lib_dirs)
  if(EXISTS ${_dir}/CMakeLists.txt)
    cmake_path(GET _dir FILENAME _name)
    helmsman_selected(${_name} _selected)
    # libs that need DDS (the bus and the service node) come after the generated types.
    if(_selected AND NOT _name IN_LIST _dds_libs)
      add_subdirectory(${_dir})
    endif()
  endif()
endforeach()

# Offline command-line tools over the pure libraries (no DDS): tools/<name>/CMakeLists.txt.
file(GLOB _tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/tools/*)
list(SORT _tool_dirs)
foreach(_dir IN LISTS _tool_dirs)
  cmake_path(GET _dir FILENAME _name)
  helmsman_selected(${_name} _selected)
  if(EXISTS ${_dir}/CMakeLists.txt AND _selected AND NOT _name IN_LIST _dds_tools)
    add_subdirectory(${_dir})
  endif()
endforeach()

if(HELMSMAN_DDS)
  add_subdirectory(idl)
  foreach(_name IN LISTS _dds_libs)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/libs/${_name}/CMakeLists.txt)
      add_subdirectory(libs/${_name})
    endif()
  endforeach()
  foreach(_name IN LISTS _dds_tools)
    add_subdirectory(tools/${_name})
  endforeach()
  add_subdirectory(services)
  if(HELMSMAN_TESTS)
    add_subdirectory(tests)
  endif()
endif()

if(HELMSMAN_TESTS)
  helmsman_cli_table_tests()
endif()
