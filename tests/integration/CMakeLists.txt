helmsman_test(node_integration_test SOURCES node_test.cpp LIBS helmsman::bus
  LABEL integration TIMEOUT 120)
target_include_directories(node_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/contract)
target_compile_definitions(node_integration_test PRIVATE
  HELMSMAN_MONITOR="$<TARGET_FILE:helmsman-monitor>")
add_dependencies(node_integration_test helmsman-monitor)
