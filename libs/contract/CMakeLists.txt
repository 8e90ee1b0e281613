# The topic contract (idl/topics.yaml) as data: parsed, QoS-checked, rendered as a table.
# The file is embedded at build time so that services need no shared file system.
set(_contract ${PROJECT_SOURCE_DIR}/idl/topics.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_contract})
file(READ ${_contract} HELMSMAN_CONTRACT_TEXT)
configure_file(src/embedded.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded.cpp @ONLY)

helmsman_library(contract
  SOURCES src/contract.cpp src/qos.cpp src/security.cpp src/table.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded.cpp
  PUBLIC helmsman::config helmsman::support)

# No number or choice among its flags: the bad value is a missing one.
helmsman_executable(helmsman-contract SOURCES src/main.cpp
  LIBS helmsman::cli helmsman::contract nlohmann_json::nlohmann_json
  CLI PREFIX table VALUE --update)

if(HELMSMAN_TESTS)
  helmsman_test(contract_model_test SOURCES test/contract_test.cpp test/security_test.cpp
    LIBS helmsman::contract
    LABEL contract)
  target_compile_definitions(contract_model_test PRIVATE
    HELMSMAN_README="${PROJECT_SOURCE_DIR}/README.md")
endif()
