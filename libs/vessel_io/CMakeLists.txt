# The Tito Neri's own wire protocols and the vessel gateway's pure core (no DDS, no clock):
# the Arduino firmware's serial line protocol (and an emulator of the firmware, for the
# simulator), NMEA 0183, WGS84 <-> local NED, the velocity/yaw-rate estimator,
# GatewayLoop, and the lab's ROS 2 interface as plain data (and an emulator of its bridge).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)

helmsman_library(vessel_io
  SOURCES src/firmware_protocol.cpp src/firmware_emulator.cpp src/nmea.cpp src/local_frame.cpp
    src/nav_estimator.cpp src/gateway_loop.cpp src/ros2_interface.cpp src/bridge_emulator.cpp
  PUBLIC helmsman::support PRIVATE PkgConfig::GEOGRAPHICLIB)

# The datum as the config files spell it, apart so that the wire protocols need no YAML.
add_library(helmsman_vessel_io_config src/datum_config.cpp)
add_library(helmsman::vessel_io_config ALIAS helmsman_vessel_io_config)
target_link_libraries(helmsman_vessel_io_config PUBLIC helmsman::vessel_io helmsman::config)
helmsman_warnings(helmsman_vessel_io_config)

if(HELMSMAN_TESTS)
  helmsman_test(vessel_io_test
    SOURCES test/firmware_protocol_test.cpp test/nmea_test.cpp test/local_frame_test.cpp
            test/gateway_loop_test.cpp test/firmware_emulator_test.cpp test/ros2_interface_test.cpp
    LIBS helmsman::vessel_io)
endif()

# libFuzzer targets (preset fuzz, clang; cmake/Targets.cmake helmsman_fuzz): the serial line
# and NMEA parsers, and the ros2 backend's sample decoding, through the whole GatewayLoop.
if(HELMSMAN_FUZZ)
  foreach(input serial_line nmea ros2_sample)
    helmsman_fuzz(${input} LIBS helmsman::vessel_io)
  endforeach()
endif()
