# helmsman-gwbench: the vessel gateway's latency on the boat's wire protocols
# (./helmsman bench gateway): helmsman-gateway against a pty and NMEA server it plays (serial)
# and against the lab's ROS 2 bridge it plays (ros2).
if(NOT HELMSMAN_DDS)
  return()
endif()
helmsman_executable(helmsman-gwbench SOURCES main.cpp
  LIBS helmsman::bus helmsman::cli helmsman::machine helmsman::support helmsman::support_process
    helmsman::vessel_io nlohmann_json::nlohmann_json
  BINARY_DIR CLI PREFIX run VALUE --samples 5x)
