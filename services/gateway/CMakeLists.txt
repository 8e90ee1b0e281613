# helmsman-gateway: the thin DDS node over libs/vessel_io (the contract's vessel_gateway).
helmsman_service(gateway CORE_SOURCES src/convert.cpp src/settings.cpp src/links.cpp src/ros2_link.cpp
  CORE_LIBS helmsman::bus helmsman::vessel_io_config helmsman::config
  SOURCES src/main.cpp src/gateway_service.cpp)

if(HELMSMAN_TESTS)
  helmsman_test(gateway_unit_test SOURCES test/gateway_core_test.cpp LIBS helmsman_gateway_service)
endif()
