# helmsman-perctool: evaluate the perception pipeline against the synthetic camera's ground
# truth, and time it per stage, without any DDS.
helmsman_core(helmsman_perctool_eval SOURCES src/eval.cpp
  LIBS helmsman::perception_config helmsman::camera helmsman::frame_folder
    nlohmann_json::nlohmann_json)
helmsman_executable(helmsman-perctool SOURCES src/main.cpp src/bench.cpp
  LIBS helmsman_perctool_eval helmsman::frame_folder helmsman::cli helmsman::perception_config helmsman::camera
    helmsman::machine helmsman::scenario helmsman::config helmsman::support
    nlohmann_json::nlohmann_json
  CLI PREFIX bench VALUE --frames 5x)

if(HELMSMAN_TESTS)
  helmsman_test(perctool_eval_test SOURCES test/eval_test.cpp LIBS helmsman_perctool_eval
    TIMEOUT 300)
endif()
