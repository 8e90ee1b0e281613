# helmsman-camera: an RGB-D frame folder published as helmsman/camera_frame, a drop-in for
# the simulator's camera (the contract's camera role).
helmsman_executable(helmsman-camera SOURCES src/main.cpp
  LIBS helmsman::frame_folder helmsman_simulator_service helmsman::bus helmsman::cli
    nlohmann_json::nlohmann_json spdlog::spdlog
  CLI PREFIX --from . VALUE --rate 5x)
