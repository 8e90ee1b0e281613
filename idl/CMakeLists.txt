# Message types generated at build time from the IDL (never committed):
#   helmsman::msgs_fastdds  C++ types + PubSubTypes from fastddsgen, for the services
#   helmsman::msgs_cyclone  C types + topic descriptors from Cyclone's idlc, for the
#                           independent conformance checker and contract tests
find_package(fastrtps REQUIRED)
find_package(fastcdr REQUIRED)
find_package(CycloneDDS REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
find_program(IDLC idlc REQUIRED)

set(HELMSMAN_IDL_NAMES common vessel guidance perception system)
set(_idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/helmsman)
set(_fast_out ${CMAKE_CURRENT_BINARY_DIR}/fastdds/helmsman/msg)
set(_cyc_out ${CMAKE_CURRENT_BINARY_DIR}/cyclone/helmsman/msg_c)
set(_idl_files "")
set(_fast_srcs "")
set(_cyc_srcs "")
foreach(_n IN LISTS HELMSMAN_IDL_NAMES)
  list(APPEND _idl_files ${_idl_dir}/${_n}.idl)
  list(APPEND _fast_srcs ${_fast_out}/${_n}.cxx ${_fast_out}/${_n}PubSubTypes.cxx)
  list(APPEND _cyc_srcs ${_cyc_out}/${_n}.c)
endforeach()

add_custom_command(
  OUTPUT ${_fast_srcs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_fast_out}
  COMMAND ${FASTDDSGEN} -replace -d ${_fast_out} -I ${_idl_dir} ${_idl_files} > fastddsgen.log
  DEPENDS ${_idl_files}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "fastddsgen: C++ types for Fast DDS"
  VERBATIM)

set(_idlc_cmds "")
foreach(_n IN LISTS HELMSMAN_IDL_NAMES)
  list(APPEND _idlc_cmds COMMAND ${IDLC} -x final -I ${_idl_dir} -o ${_cyc_out} ${_idl_dir}/${_n}.idl)
endforeach()
add_custom_command(
  OUTPUT ${_cyc_srcs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_cyc_out}
  ${_idlc_cmds}
  DEPENDS ${_idl_files}
  COMMENT "idlc: C types for Cyclone DDS"
  VERBATIM)

add_library(helmsman_msgs_fastdds ${_fast_srcs})
add_library(helmsman::msgs_fastdds ALIAS helmsman_msgs_fastdds)
target_include_directories(helmsman_msgs_fastdds SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/fastdds)
target_link_libraries(helmsman_msgs_fastdds PUBLIC fastrtps fastcdr)
target_compile_options(helmsman_msgs_fastdds PRIVATE -w)

add_library(helmsman_msgs_cyclone ${_cyc_srcs})
add_library(helmsman::msgs_cyclone ALIAS helmsman_msgs_cyclone)
target_include_directories(helmsman_msgs_cyclone SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/cyclone)
target_link_libraries(helmsman_msgs_cyclone PUBLIC CycloneDDS::ddsc)
target_compile_options(helmsman_msgs_cyclone PRIVATE -w)

# The IDL files in dependency order, for libs/bus's embedded schema text (bus::idl_text()).
set(HELMSMAN_IDL_FILES ${_idl_files} CACHE INTERNAL "")

# The contract file itself, for tools that need its path at run time.
set(HELMSMAN_CONTRACT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/topics.yaml CACHE INTERNAL "")
