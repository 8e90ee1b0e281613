# An operator's mission for a running stack (./helmsman mission send): the mission file,
# completed from the scenario, and validated against its static obstacles. Pure.
helmsman_library(mission SOURCES src/mission.cpp
  PUBLIC helmsman::scenario helmsman::geometry helmsman::config)

if(HELMSMAN_TESTS)
  helmsman_test(mission_test SOURCES test/mission_test.cpp LIBS helmsman::mission SOURCE_DIR)
endif()
