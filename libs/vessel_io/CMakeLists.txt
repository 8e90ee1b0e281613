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

if(HELMSMAN_TESTS)
  helmsman_test(vessel_io_test
    SOURCES test/firmware_protocol_test.cpp test/nmea_test.cpp test/local_frame_test.cpp
            test/gateway_loop_test.cpp test/firmware_emulator_test.cpp test/ros2_interface_test.cpp
    LIBS helmsman::vessel_io)
endif()

# libFuzzer targets (preset fuzz, clang): the serial line and NMEA parsers, and the ros2
# backend's sample decoding, through the whole GatewayLoop, from the seed corpora,
# $HELMSMAN_FUZZ_SECONDS (default 20) each. New inputs go to the build tree, never into the
# committed seeds.
if(HELMSMAN_FUZZ)
  foreach(input serial_line nmea ros2_sample)
    add_executable(${input}_fuzz fuzz/${input}_fuzz.cpp)
    target_link_libraries(${input}_fuzz PRIVATE helmsman::vessel_io)
    target_link_options(${input}_fuzz PRIVATE -fsanitize=fuzzer)
    helmsman_warnings(${input}_fuzz)
    set(found ${CMAKE_CURRENT_BINARY_DIR}/fuzz_found/${input})
    add_test(NAME fuzz.${input} COMMAND sh -c "mkdir -p '${found}' && exec \"$0\" \
      -max_total_time=\${HELMSMAN_FUZZ_SECONDS:-20} -seed=1 \
      -print_final_stats=1 '${found}' '${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${input}'"
      $<TARGET_FILE:${input}_fuzz>)
    set_tests_properties(fuzz.${input} PROPERTIES LABELS fuzz TIMEOUT 600)
  endforeach()
endif()
