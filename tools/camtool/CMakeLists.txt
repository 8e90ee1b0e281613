# helmsman-camtool: look at and time the synthetic RGB-D camera without any DDS.
helmsman_executable(helmsman-camtool SOURCES src/main.cpp src/netpbm.cpp
  LIBS helmsman::camera helmsman::frame_folder helmsman::cli helmsman::machine helmsman::support
    nlohmann_json::nlohmann_json
  CLI PREFIX bench VALUE --frames 5x)
