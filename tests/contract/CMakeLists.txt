add_library(helmsman_test_samples STATIC samples.cpp)
target_link_libraries(helmsman_test_samples PUBLIC helmsman::bus)
target_include_directories(helmsman_test_samples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

helmsman_test(contract_interop_test SOURCES interop_test.cpp LIBS helmsman_test_samples
  LABEL contract TIMEOUT 60)
target_compile_definitions(contract_interop_test PRIVATE
  HELMSMAN_DDSCHECK="$<TARGET_FILE:helmsman-ddscheck>")
add_dependencies(contract_interop_test helmsman-ddscheck)

helmsman_test(contract_bus_test SOURCES bus_test.cpp LIBS helmsman_test_samples
  LABEL contract TIMEOUT 60)

helmsman_test(contract_endpoints_test SOURCES endpoints_test.cpp LIBS nlohmann_json::nlohmann_json
  LABEL contract TIMEOUT 120)
target_include_directories(contract_endpoints_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(contract_endpoints_test PRIVATE
  HELMSMAN_DDSCHECK="$<TARGET_FILE:helmsman-ddscheck>"
  HELMSMAN_MONITOR="$<TARGET_FILE:helmsman-monitor>"
  HELMSMAN_SIMULATOR="$<TARGET_FILE:helmsman-simulator>"
  HELMSMAN_GUIDANCE="$<TARGET_FILE:helmsman-guidance>"
  HELMSMAN_PERCEPTION="$<TARGET_FILE:helmsman-perception>"
  HELMSMAN_CONTROL="$<TARGET_FILE:helmsman-control>"
  HELMSMAN_EVALUATION="$<TARGET_FILE:helmsman-evaluation>"
  HELMSMAN_GATEWAY="$<TARGET_FILE:helmsman-gateway>"
  HELMSMAN_RECORDER="$<TARGET_FILE:helmsman-recorder>"
  HELMSMAN_BRIDGE="$<TARGET_FILE:helmsman-bridge>"
  HELMSMAN_BRIDGE_PORT="28765"
  HELMSMAN_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/endpoints_run"
  HELMSMAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(contract_endpoints_test helmsman-ddscheck helmsman-monitor helmsman-simulator
  helmsman-guidance helmsman-perception helmsman-control helmsman-evaluation helmsman-gateway
  helmsman-recorder helmsman-bridge)

# The vessel gateway's ROS 2 output decoded by Cyclone DDS's own generated types.
helmsman_test(contract_gateway_ros2_test SOURCES gateway_ros2_test.cpp
  LIBS helmsman::bus helmsman_cyclone_support LABEL contract TIMEOUT 60)
target_include_directories(contract_gateway_ros2_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(contract_gateway_ros2_test PRIVATE
  HELMSMAN_GATEWAY="$<TARGET_FILE:helmsman-gateway>")
add_dependencies(contract_gateway_ros2_test helmsman-gateway)
