# helmsman-camtool: look at and time the synthetic RGB-D camera without any DDS.
add_executable(helmsman-camtool src/main.cpp src/netpbm.cpp)
target_link_libraries(helmsman-camtool PRIVATE helmsman::camera helmsman::machine
  nlohmann_json::nlohmann_json)
helmsman_warnings(helmsman-camtool)
