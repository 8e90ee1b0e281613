# helmsman-scenario: scenario runs and the scenario suite, lockstep (no DDS).
helmsman_executable(helmsman-scenario
  SOURCES src/main.cpp src/imazu.cpp src/report.cpp src/run_folder.cpp
  LIBS helmsman::cli helmsman::lockstep helmsman::report helmsman::runfolder
    nlohmann_json::nlohmann_json
  SOURCE_DIR CLI PREFIX suite VALUE --planner nowhere)

if(HELMSMAN_TESTS)
  helmsman_usage_tests(scenario_tool helmsman-scenario BAD run --controller lqr)
  # The committed Imazu scenarios are the generator's output (they cannot drift).
  add_test(NAME scenario_tool.imazu_up_to_date COMMAND helmsman-scenario imazu --all
    --check ${PROJECT_SOURCE_DIR}/config/scenarios/imazu)
  add_test(NAME scenario_tool.imazu_bad_usage COMMAND helmsman-scenario imazu --out x --meet-s -1)
  set_tests_properties(scenario_tool.imazu_bad_usage PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(scenario_tool.imazu_up_to_date scenario_tool.imazu_bad_usage
    PROPERTIES LABELS unit TIMEOUT 60)
  # The paper scenario with the PID on one global plan: a mission that succeeds (exit 0,
  # goal reached without collision, clearance kept). Global, not the default receding
  # mode: the receding planner replans against the wall clock, and on a machine loaded
  # tenfold (or under a sanitizer) its replans come late and the PID does not arrive; the
  # global plan's seed and switch descent give a near-optimal incumbent long before the
  # 20 s limit. Label slow: that limit is wall-clock time (about 22 s here).
  helmsman_json_test(scenario_tool.run_paper_json
    COMMAND helmsman-scenario run ${PROJECT_SOURCE_DIR}/config/scenarios/paper.yaml
      --controller pid --planner global --fast --json
    CHECKS "success==true" "goal_reached==true" "collisions==0" "max_path_deviation_m<0.6"
    LABEL slow TIMEOUT 240)
  # The suite's JSON carries the encounter KPIs per scenario (a one-scenario suite: Imazu 1,
  # head-on, must be avoided by a course change). Receding plans run on the wall clock, so
  # success may differ under load or a sanitizer: exit 0 or 1, the KPIs checked.
  file(COPY ${PROJECT_SOURCE_DIR}/config/scenarios/imazu/imazu_01.yaml
    DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/suite_imazu_01)
  helmsman_json_test(scenario_tool.suite_encounter_kpis_json
    COMMAND helmsman-scenario suite --scenarios ${CMAKE_CURRENT_BINARY_DIR}/suite_imazu_01
      --controller mpc --fast --json
    EXIT_CODE 0 1
    CHECKS "succeeded<=1" "all_succeeded!=null" "scenarios.0.name==imazu_01"
      "scenarios.0.success!=null" "scenarios.0.collisions==0" "scenarios.0.min_clearance_m>0"
      "scenarios.0.colregs_violations>=0" "scenarios.0.first_action_s>=0"
      "scenarios.0.first_action_s<40" "scenarios.0.max_course_change_deg>5"
    LABEL slow TIMEOUT 600)

  # Progress on stderr, stdout pure JSON with --json (two short open-water legs).
  add_test(NAME scenario_tool.suite_progress COMMAND ${CMAKE_COMMAND}
    -DSCENARIO=$<TARGET_FILE:helmsman-scenario> -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/test/suite
    -P ${CMAKE_CURRENT_SOURCE_DIR}/test/suite_progress.cmake)
  set_tests_properties(scenario_tool.suite_progress PROPERTIES LABELS unit TIMEOUT 300)
endif()

# End to end through both executables: the run folder and its report.
if(HELMSMAN_TESTS AND TARGET helmsman-report)
  helmsman_test(run_folder_test SOURCES test/run_folder_test.cpp LIBS helmsman::runfolder
    LABEL integration TIMEOUT 180 SOURCE_DIR)
  target_compile_definitions(run_folder_test PRIVATE HELMSMAN_SCENARIO_EXE="$<TARGET_FILE:helmsman-scenario>"
    HELMSMAN_REPORT_EXE="$<TARGET_FILE:helmsman-report>")
  add_dependencies(run_folder_test helmsman-scenario helmsman-report)
endif()
