# Typed Fast DDS layer for the services (QoS from the contract, events surfaced), and the
# serialized endpoints of the recorder and replay.

# The message IDL without preprocessor lines, compiled in as the recordings' omgidl schema.
if(NOT HELMSMAN_IDL_FILES)
  message(FATAL_ERROR "libs/bus: HELMSMAN_IDL_FILES is empty (set by idl/CMakeLists.txt)")
endif()
set(HELMSMAN_IDL_TEXT "")
foreach(_file IN LISTS HELMSMAN_IDL_FILES)
  file(READ ${_file} _text)
  string(REGEX REPLACE "(^|\n)#[^\n]*" "\\1" _text "${_text}")
  string(APPEND HELMSMAN_IDL_TEXT "${_text}\n")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HELMSMAN_IDL_FILES})
configure_file(src/idl_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/idl_text.cpp @ONLY)

find_package(OpenSSL REQUIRED)  # checks refused DDS Security credentials (src/security.cpp)
helmsman_library(bus
  SOURCES src/bounds.cpp src/participant.cpp src/qos.cpp src/security.cpp src/serialized.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/idl_text.cpp
  PUBLIC helmsman::contract helmsman::msgs_fastdds
  PRIVATE OpenSSL::Crypto)
