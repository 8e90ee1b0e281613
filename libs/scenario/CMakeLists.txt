helmsman_library(scenario SOURCES src/scenario.cpp src/traffic.cpp src/imazu.cpp
  PUBLIC helmsman::config helmsman::geometry)

if(HELMSMAN_TESTS)
  helmsman_test(scenario_test SOURCES test/scenario_test.cpp test/imazu_test.cpp LIBS helmsman::scenario SOURCE_DIR)
endif()

# libFuzzer target (preset fuzz, clang): the scenario loader.
if(HELMSMAN_FUZZ)
  helmsman_fuzz(scenario LIBS helmsman::scenario)
endif()
