# Message types generated at build time from the IDL (never committed), idl/helmsman/ and
# idl/ros2/:
#   helmsman::msgs_fastdds  C++ types + PubSubTypes from fastddsgen, for the services
#   helmsman::msgs_cyclone  C types + topic descriptors from Cyclone's idlc, for the
#                           independent conformance checker and contract tests
find_package(fastrtps REQUIRED)
find_package(fastcdr REQUIRED)
find_package(CycloneDDS REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
find_program(IDLC idlc REQUIRED)

# generate_idl(DIR dir NAMES n... FAST_OUT d CYCLONE_OUT d): fastddsgen and idlc over
# dir/<n>.idl; appends the generated sources to _fast_srcs / _cyc_srcs.
function(generate_idl)
  cmake_parse_arguments(G "" "DIR;FAST_OUT;CYCLONE_OUT;LABEL" "NAMES" ${ARGN})
  set(idl "")
  set(fast "")
  set(cyc "")
  set(idlc_cmds "")
  foreach(n IN LISTS G_NAMES)
    list(APPEND idl ${G_DIR}/${n}.idl)
    list(APPEND fast ${G_FAST_OUT}/${n}.cxx ${G_FAST_OUT}/${n}PubSubTypes.cxx)
    list(APPEND cyc ${G_CYCLONE_OUT}/${n}.c)
    list(APPEND idlc_cmds COMMAND ${IDLC} -x final -I ${G_DIR} -o ${G_CYCLONE_OUT} ${G_DIR}/${n}.idl)
  endforeach()
  add_custom_command(
    OUTPUT ${fast}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${G_FAST_OUT}
    COMMAND ${FASTDDSGEN} -replace -d ${G_FAST_OUT} -I ${G_DIR} ${idl} > fastddsgen_${G_LABEL}.log
    DEPENDS ${idl}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "fastddsgen: C++ types for Fast DDS (${G_LABEL})"
    VERBATIM)
  add_custom_command(
    OUTPUT ${cyc}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${G_CYCLONE_OUT}
    ${idlc_cmds}
    DEPENDS ${idl}
    COMMENT "idlc: C types for Cyclone DDS (${G_LABEL})"
    VERBATIM)
  set(_fast_srcs ${_fast_srcs} ${fast} PARENT_SCOPE)
  set(_cyc_srcs ${_cyc_srcs} ${cyc} PARENT_SCOPE)
endfunction()

set(_fast_srcs "")
set(_cyc_srcs "")
# Helmsman's own messages: <helmsman/msg/NAME.h> (Fast DDS), <helmsman/msg_c/NAME.h> (Cyclone).
set(_helmsman_idl common vessel guidance perception system)  # in dependency order
generate_idl(LABEL helmsman DIR ${CMAKE_CURRENT_SOURCE_DIR}/helmsman
  NAMES ${_helmsman_idl}
  FAST_OUT ${CMAKE_CURRENT_BINARY_DIR}/fastdds/helmsman/msg
  CYCLONE_OUT ${CMAKE_CURRENT_BINARY_DIR}/cyclone/helmsman/msg_c)
# The ROS 2 messages of the Tito Neri's ROS 2 interface, in ROS 2's DDS naming (the vessel
# gateway's ros2 backend): <helmsman/ros2/NAME.h>, <helmsman/ros2_c/NAME.h>.
generate_idl(LABEL ros2 DIR ${CMAKE_CURRENT_SOURCE_DIR}/ros2
  NAMES builtin_interfaces std_msgs geometry_msgs sensor_msgs
  FAST_OUT ${CMAKE_CURRENT_BINARY_DIR}/fastdds/helmsman/ros2
  CYCLONE_OUT ${CMAKE_CURRENT_BINARY_DIR}/cyclone/helmsman/ros2_c)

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

# Helmsman's IDL files in dependency order, for libs/bus's embedded schema text
# (bus::idl_text(), the recordings' and the live view's omgidl schemas).
list(TRANSFORM _helmsman_idl PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/helmsman/)
list(TRANSFORM _helmsman_idl APPEND .idl)
set(HELMSMAN_IDL_FILES ${_helmsman_idl} CACHE INTERNAL "")

# The contract file itself, for tools that need its path at run time.
set(HELMSMAN_CONTRACT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/topics.yaml CACHE INTERNAL "")
