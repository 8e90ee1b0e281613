helmsman_test(node_integration_test SOURCES node_test.cpp LIBS helmsman::bus
  LABEL integration TIMEOUT 120)
target_include_directories(node_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/contract)
target_compile_definitions(node_integration_test PRIVATE
  HELMSMAN_MONITOR="$<TARGET_FILE:helmsman-monitor>")
add_dependencies(node_integration_test helmsman-monitor)

add_test(NAME multihost_discovery COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost.sh
  $<TARGET_FILE:helmsman-monitor>)
set_tests_properties(multihost_discovery PROPERTIES LABELS integration TIMEOUT 60
  SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

helmsman_test(simulator_integration_test SOURCES simulator_test.cpp LIBS helmsman::bus
  LABEL integration TIMEOUT 60)
target_include_directories(simulator_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/contract)
target_compile_definitions(simulator_integration_test PRIVATE
  HELMSMAN_SIMULATOR="$<TARGET_FILE:helmsman-simulator>")
add_dependencies(simulator_integration_test helmsman-simulator)

helmsman_test(guidance_integration_test SOURCES guidance_test.cpp LIBS helmsman::bus
  LABEL integration TIMEOUT 90)
target_include_directories(guidance_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/contract)
target_compile_definitions(guidance_integration_test PRIVATE
  HELMSMAN_SIMULATOR="$<TARGET_FILE:helmsman-simulator>"
  HELMSMAN_GUIDANCE="$<TARGET_FILE:helmsman-guidance>"
  HELMSMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(guidance_integration_test helmsman-simulator helmsman-guidance)

helmsman_test(perception_integration_test SOURCES perception_test.cpp LIBS helmsman::bus
  LABEL integration TIMEOUT 60)
target_include_directories(perception_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/contract)
target_compile_definitions(perception_integration_test PRIVATE
  HELMSMAN_SIMULATOR="$<TARGET_FILE:helmsman-simulator>"
  HELMSMAN_PERCEPTION="$<TARGET_FILE:helmsman-perception>"
  HELMSMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(perception_integration_test helmsman-simulator helmsman-perception)

helmsman_test(control_integration_test SOURCES control_test.cpp LIBS helmsman::bus
  LABEL integration TIMEOUT 60)
target_include_directories(control_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/contract)
target_compile_definitions(control_integration_test PRIVATE
  HELMSMAN_SIMULATOR="$<TARGET_FILE:helmsman-simulator>"
  HELMSMAN_GUIDANCE="$<TARGET_FILE:helmsman-guidance>"
  HELMSMAN_CONTROL="$<TARGET_FILE:helmsman-control>"
  HELMSMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(control_integration_test helmsman-simulator helmsman-guidance helmsman-control)

add_test(NAME launcher_up_down COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launcher.sh
  ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(launcher_up_down PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)
