# helmsman-missiontool: sets or replaces the mission of a running stack, as an operator on
# the boat would (./helmsman mission send); the checks are libs/mission's.
helmsman_executable(helmsman-missiontool SOURCES main.cpp
  LIBS helmsman::mission helmsman::bus helmsman::cli nlohmann_json::nlohmann_json
  CLI PREFIX send --goal 1,1 VALUE --margin 5x)
