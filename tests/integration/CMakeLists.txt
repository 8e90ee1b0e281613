# service_test(name SOURCE file TIMEOUT s SERVICES svc...): a gtest that starts the listed
# service binaries as child processes; each path is HELMSMAN_<SVC> in the test.
function(service_test name)
  cmake_parse_arguments(S "" "SOURCE;TIMEOUT" "SERVICES" ${ARGN})
  helmsman_test(${name} SOURCES ${S_SOURCE} LIBS helmsman::bus LABEL integration
    TIMEOUT ${S_TIMEOUT} SOURCE_DIR)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/contract)
  foreach(svc IN LISTS S_SERVICES)
    string(TOUPPER ${svc} upper)
    target_compile_definitions(${name} PRIVATE
      HELMSMAN_${upper}="$<TARGET_FILE:helmsman-${svc}>")
    add_dependencies(${name} helmsman-${svc})
  endforeach()
endfunction()

service_test(node_integration_test SOURCE node_test.cpp TIMEOUT 120 SERVICES monitor)
service_test(simulator_integration_test SOURCE simulator_test.cpp TIMEOUT 60
  SERVICES simulator)
service_test(guidance_integration_test SOURCE guidance_test.cpp TIMEOUT 150
  SERVICES simulator guidance missiontool)
target_link_libraries(guidance_integration_test PRIVATE helmsman::planner helmsman::scenario
  helmsman::lockstep)
service_test(perception_integration_test SOURCE perception_test.cpp TIMEOUT 120
  SERVICES simulator perception camera camtool)
target_link_libraries(perception_integration_test PRIVATE helmsman::frame_folder)
service_test(control_integration_test SOURCE control_test.cpp TIMEOUT 60
  SERVICES simulator guidance control)

add_test(NAME multihost_discovery COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost.sh
  $<TARGET_FILE:helmsman-monitor>)
set_tests_properties(multihost_discovery PROPERTIES LABELS integration TIMEOUT 60
  SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

add_test(NAME launcher_up_down COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launcher.sh
  ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(launcher_up_down PROPERTIES LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)
# The mission and fault benches' spread, summary and usage (no stack is started).
add_test(NAME stackbench_logic COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stackbench.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(stackbench_logic PROPERTIES LABELS unit TIMEOUT 60)
service_test(evaluation_integration_test SOURCE evaluation_test.cpp TIMEOUT 120
  SERVICES evaluation status kpis)
target_link_libraries(evaluation_integration_test PRIVATE nlohmann_json::nlohmann_json)

# The paper scenario and one moving-vessel encounter over the real services at real time.
# Only in optimised builds: at real time the outcome depends on the services keeping their
# rates, which a sanitizer build does not (its other integration tests cover the services).
set(_dds_scenarios paper crossing_starboard)
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
  set(_dds_scenarios)
endif()
foreach(_scenario ${_dds_scenarios})
  add_test(NAME dds_scenario_${_scenario} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_scenario.sh
    ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR}/config/scenarios/${_scenario}.yaml)
  set_tests_properties(dds_scenario_${_scenario} PROPERTIES LABELS "integration;dds_scenario"
    TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()
# The paper's way: one global plan, perception reporting the far boxes late (the plan
# gives way to receding horizon once one blocks it).
if(_dds_scenarios)
  add_test(NAME dds_scenario_paper_global COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_scenario.sh
    ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/config/scenarios/paper.yaml
    230 --planner global)
  set_tests_properties(dds_scenario_paper_global PROPERTIES LABELS "integration;dds_scenario"
    TIMEOUT 300 RUN_SERIAL TRUE)
  # The same through the vessel gateway: the simulator behind the boat's serial and NMEA
  # wire protocols, helmsman-gateway driving it (./helmsman up --vessel gateway-serial).
  foreach(_vessel gateway-serial)
    string(REPLACE "-" "_" _name ${_vessel})
    add_test(NAME dds_scenario_paper_${_name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_scenario.sh
      ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
      ${PROJECT_SOURCE_DIR}/config/scenarios/paper.yaml 230 --vessel ${_vessel})
    set_tests_properties(dds_scenario_paper_${_name} PROPERTIES
      LABELS "integration;dds_scenario" TIMEOUT 300 RUN_SERIAL TRUE)
  endforeach()
endif()

# Two three-target Imazu encounters (three tugs converging from starboard; 14: courses 270,
# 350 and 315 deg, 18: 225, 345 and 330 deg) over the whole stack, perception from the
# synthetic bow and side cameras (the scenario's camera.side_yaw_rad): about 2 min each.
if(_dds_scenarios)
  foreach(_situation 14 18)
    add_test(NAME dds_scenario_imazu_${_situation} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_scenario.sh
      ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
      ${PROJECT_SOURCE_DIR}/config/scenarios/imazu/imazu_${_situation}.yaml 230)
    set_tests_properties(dds_scenario_imazu_${_situation} PROPERTIES
      LABELS "integration;dds_scenario" TIMEOUT 300 RUN_SERIAL TRUE)
  endforeach()
endif()

# Every shipped config/*.yaml is read whole by its loader: each service starts on its own
# file (the strict reader rejects any key no loader consumed, exit 2) and stops by itself;
# planner.yaml is the guidance service's planner_file (and libs/planner's test compares it
# with the struct defaults). A new file here without a loader fails its test by name.
file(GLOB _shipped_configs ${PROJECT_SOURCE_DIR}/config/*.yaml)
set(_config_domain 200)
foreach(_file IN LISTS _shipped_configs)
  cmake_path(GET _file STEM _stem)
  if(TARGET helmsman-${_stem})
    add_test(NAME shipped_config_${_stem} COMMAND helmsman-${_stem} --config ${_file}
      --domain ${_config_domain} --run-for 0.5 --log-level warn
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(shipped_config_${_stem} PROPERTIES LABELS integration TIMEOUT 60)
    math(EXPR _config_domain "${_config_domain} + 1")
  elseif(NOT _stem STREQUAL "planner")
    add_test(NAME shipped_config_${_stem} COMMAND sh -c
      "echo 'config/${_stem}.yaml: no service or test loads it (tests/integration/CMakeLists.txt)'; exit 1")
    set_tests_properties(shipped_config_${_stem} PROPERTIES LABELS integration)
  endif()
endforeach()

# The vessel gateway on the boat's wire protocols: with the simulator's serial own-ship I/O
# (pty + NMEA over loopback TCP) and against a fake boat the test plays itself; the same
# for the ros2 backend with the simulator as the lab's ROS 2 bridge and a fake bridge.
service_test(gateway_integration_test SOURCE gateway_test.cpp TIMEOUT 240
  SERVICES simulator gateway)
target_link_libraries(gateway_integration_test PRIVATE helmsman::vessel_io)

# The recorder over real DDS, its file read by an independent reader (node, @mcap/core), and
# replayed onto the bus by helmsman-replay.
find_program(HELMSMAN_NODE_PROGRAM node REQUIRED)
service_test(recorder_integration_test SOURCE recorder_test.cpp TIMEOUT 120 SERVICES recorder)
target_link_libraries(recorder_integration_test PRIVATE helmsman_test_samples helmsman::recording
  nlohmann_json::nlohmann_json)
target_compile_definitions(recorder_integration_test PRIVATE
  HELMSMAN_NODE="${HELMSMAN_NODE_PROGRAM}" HELMSMAN_REPLAY="$<TARGET_FILE:helmsman-replay>")
add_dependencies(recorder_integration_test helmsman-replay)

# The live view over real DDS and a real WebSocket, checked by an independent Foxglove
# client (node, @foxglove/ws-protocol and the omgidl decoder, tests/foxglove).
service_test(bridge_integration_test SOURCE bridge_test.cpp TIMEOUT 120 SERVICES bridge)
target_link_libraries(bridge_integration_test PRIVATE helmsman_test_samples
  nlohmann_json::nlohmann_json)
target_compile_definitions(bridge_integration_test PRIVATE
  HELMSMAN_NODE="${HELMSMAN_NODE_PROGRAM}")

# DDS Security: the simulator with its role's credentials (./helmsman security init) against
# an intruder without credentials, an impostor with another role's, tampered files.
service_test(security_integration_test SOURCE security_test.cpp TIMEOUT 120
  SERVICES simulator contract)
target_compile_definitions(security_integration_test PRIVATE
  HELMSMAN_BINARY_DIR="${PROJECT_BINARY_DIR}")

# The web dashboard in headless Chromium during a run of simulator, perception, guidance,
# control and the bridge (skipped without Debian's chromium).
service_test(dashboard_integration_test SOURCE dashboard_test.cpp TIMEOUT 600
  SERVICES simulator perception guidance control bridge)

# The vendored Foxglove IDL of the live view's scene is @foxglove/schemas' own.
add_test(NAME foxglove_idl_vendored COMMAND ${HELMSMAN_NODE_PROGRAM}
  ${PROJECT_SOURCE_DIR}/tests/foxglove/check_idl.js ${PROJECT_SOURCE_DIR}/idl/foxglove)
set_tests_properties(foxglove_idl_vendored PROPERTIES LABELS unit TIMEOUT 60)

# A recorded run replayed into a fresh perception and a fresh guidance: the recorded
# obstacle lists and plans again (samples decoded from the recording).
# About 40 s in release; the sanitizer build records longer and replays perception slower.
set(_replay_timeout 300)
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
  set(_replay_timeout 1200)
endif()
service_test(replay_integration_test SOURCE replay_test.cpp TIMEOUT ${_replay_timeout}
  SERVICES simulator perception guidance recorder replay)
target_link_libraries(replay_integration_test PRIVATE helmsman::recording)
