# helmsman-simulator: the thin DDS node over libs/vessel (physics), libs/scenario (world)
# and libs/camera (RGB-D rendering). The conversions live in a small library so the unit
# test can check them without a participant.
helmsman_service(simulator CORE_SOURCES
    src/conversions.cpp
    src/scene_builder.cpp
    src/command_watchdog.cpp
    src/settings.cpp
    src/own_ship_io.cpp
    src/serial_own_ship.cpp
    src/boat_sensors.cpp
    src/ros2_own_ship.cpp
  CORE_LIBS
    helmsman::bus helmsman::node helmsman::scenario helmsman::vessel helmsman::camera
    helmsman::vessel_io_config spdlog::spdlog
  SOURCES src/main.cpp src/simulator_service.cpp src/camera_worker.cpp)

if(HELMSMAN_TESTS)
  helmsman_test(simulator_unit_test
    SOURCES test/simulator_core_test.cpp test/serial_own_ship_test.cpp
    LIBS helmsman_simulator_service SOURCE_DIR)
endif()
