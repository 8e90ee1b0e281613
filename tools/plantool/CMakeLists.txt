# helmsman-plantool: offline planning and the planner benchmark (no DDS).
add_executable(helmsman-plantool src/main.cpp src/bench.cpp src/receding_bench.cpp
  src/plan_command.cpp src/support.cpp src/layout_bench.cpp)
# The layout benchmark finds config/bench/planner_layouts.json in the checkout.
target_compile_definitions(helmsman-plantool PRIVATE HELMSMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(helmsman-plantool PRIVATE helmsman::cli helmsman::planner helmsman::scenario
  helmsman::lockstep helmsman::guidance helmsman::machine helmsman::support nlohmann_json::nlohmann_json)
helmsman_warnings(helmsman-plantool)

if(HELMSMAN_TESTS)
  # The paper scenario's global plan at N = 20 and 30 with the deployed settings: proven
  # optimal at 26.81 and 41.64 (the optima the planner's commits and figures state). The
  # proof takes about 2 s of CPU; the time limit is raised from the file's 20 s so that it
  # also completes on a loaded machine or under a sanitizer. Label slow: proofs.
  file(READ ${PROJECT_SOURCE_DIR}/config/planner.yaml _planner_yaml)
  string(REGEX REPLACE "(\n  time_limit_s:) [0-9.]+" "\\1 600.0" _planner_yaml
    "${_planner_yaml}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/planner_for_proofs.yaml "${_planner_yaml}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/config/planner.yaml)
  foreach(_case "20;26.805;26.815" "30;41.635;41.645")
    list(GET _case 0 _steps)
    list(GET _case 1 _lo)
    list(GET _case 2 _hi)
    helmsman_json_test(plantool.paper_optimum_${_steps}
      COMMAND helmsman-plantool plan --mode global --steps ${_steps} --json
        --scenario ${PROJECT_SOURCE_DIR}/config/scenarios/paper.yaml
        --config ${CMAKE_CURRENT_BINARY_DIR}/planner_for_proofs.yaml
      CHECKS "plan.status==optimal" "plan.verified==true" "plan.objective>${_lo}"
        "plan.objective<${_hi}"
      LABEL slow TIMEOUT 600)
  endforeach()
  # The receding benchmark's shape: both target counts, the replans asked for, the five-
  # target encounters with five, the executed steps clear of every target (no figure is
  # judged). Label slow: the solver works to its wall-clock limit.
  helmsman_json_test(plantool.bench_receding_shape
    COMMAND helmsman-plantool bench --receding-only --replans 12 --seed 3 --json
    CHECKS "receding.targets_3.replans==12" "receding.targets_5.replans==12"
      "receding.targets_3.targets==3" "receding.targets_5.targets==5"
      "receding.collision_steps==0" "receding.seed==3"
    LABEL slow TIMEOUT 240)
endif()
helmsman_cli_check(helmsman-plantool PREFIX plan --scenario paper.yaml VALUE --steps 5x)
