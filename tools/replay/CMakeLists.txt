# helmsman-replay: a recording (MCAP) back on the bus with its original timing.
helmsman_core(helmsman_replay_core SOURCES src/schedule.cpp LIBS helmsman::support)
helmsman_executable(helmsman-replay SOURCES src/main.cpp
  LIBS helmsman_replay_core helmsman::bus helmsman::recording helmsman::cli
    nlohmann_json::nlohmann_json spdlog::spdlog
  CLI PREFIX recording.mcap VALUE --rate 5x)

if(HELMSMAN_TESTS)
  helmsman_test(replay_schedule_test SOURCES test/schedule_test.cpp LIBS helmsman_replay_core)
endif()
