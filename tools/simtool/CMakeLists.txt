helmsman_executable(helmsman-simtool SOURCES src/main.cpp src/commands.cpp src/fit_commands.cpp
  LIBS helmsman::cli helmsman::vessel helmsman::vessel_fit helmsman::runfolder helmsman::support
       nlohmann_json::nlohmann_json SOURCE_DIR
  CLI PREFIX bench VALUE --seconds abc)

if(HELMSMAN_TESTS)
  # Smoke tests of the command-line contract: exit codes and one JSON object on stdout.
  helmsman_usage_tests(simtool helmsman-simtool BAD manoeuvre spiral)
  # Nomoto identification on the model with sensor noise: exit 0, converged, and K, T within
  # 5 % of the values the PID is tuned with (K = 0.674 1/s, T = 6.01 s; tools/ctltool).
  helmsman_json_test(simtool.identify_json COMMAND helmsman-simtool identify --json
    CHECKS "converged==true" "K>0.640" "K<0.708" "T>5.71" "T<6.31" "rms_error<0.01")
endif()

if(HELMSMAN_TESTS)
  # sim fit: an excitation trial recorded as a run folder, fitted from a start model 30 %
  # off (tools/simtool/test/tito_neri_30pct_off.yaml): the shipped values within 5 %, and
  # the fitted vessel file flies a zig-zag; bad run folders exit 2 with one JSON object.
  set(_fit ${CMAKE_CURRENT_BINARY_DIR}/fit)
  set(_start ${CMAKE_CURRENT_SOURCE_DIR}/test/tito_neri_30pct_off.yaml)
  helmsman_json_test(simtool.excite_json COMMAND helmsman-simtool excite --run-dir ${_fit}/run
    --json CHECKS "ok==true" "samples==3401")
  helmsman_json_test(simtool.fit_json COMMAND helmsman-simtool fit ${_fit}/run --vessel ${_start}
    --out ${_fit}/fitted.yaml --json
    CHECKS "converged==true" "fitted.d11_ns_per_m>2.5095" "fitted.d11_ns_per_m<2.7737"
           "fitted.d22_ns_per_m>20.808" "fitted.d22_ns_per_m<22.999"
           "fitted.d66_nms>0.09975" "fitted.d66_nms<0.11025"
           "fitted.n_rr_nms2>0.399" "fitted.n_rr_nms2<0.441"
           "fitted.thrust_per_pwm_n>3.396" "fitted.thrust_per_pwm_n<3.754"
           "start.d11_ns_per_m==3.43408" "rms_position_error_m<0.005"
           "rms_heading_error_rad<0.002" "evaluations>10")
  # Seconds in a release build, about ten times that under the sanitizers.
  set_tests_properties(simtool.fit_json PROPERTIES TIMEOUT 1800)
  helmsman_json_test(simtool.fitted_vessel_flies COMMAND helmsman-simtool manoeuvre zigzag
    --vessel ${_fit}/fitted.yaml --json CHECKS "ok==true")
  helmsman_json_test(simtool.excite_straight_json COMMAND helmsman-simtool excite
    --run-dir ${_fit}/straight --duration-s 12 --json CHECKS "ok==true")
  helmsman_json_test(simtool.fit_no_excitation COMMAND helmsman-simtool fit ${_fit}/straight
    --json CHECKS "ok==false" EXIT_CODE 2)
  helmsman_json_test(simtool.fit_missing_folder COMMAND helmsman-simtool fit ${_fit}/no-such-run
    --json CHECKS "ok==false" EXIT_CODE 2)
  helmsman_json_test(simtool.fit_malformed_folder COMMAND helmsman-simtool fit
    ${CMAKE_CURRENT_SOURCE_DIR}/test/malformed_run --json CHECKS "ok==false" EXIT_CODE 2)
  set_tests_properties(simtool.excite_json PROPERTIES FIXTURES_SETUP simtool_fit_run)
  set_tests_properties(simtool.fit_json PROPERTIES FIXTURES_REQUIRED simtool_fit_run
    FIXTURES_SETUP simtool_fitted)
  set_tests_properties(simtool.fitted_vessel_flies PROPERTIES FIXTURES_REQUIRED simtool_fitted)
  set_tests_properties(simtool.excite_straight_json PROPERTIES FIXTURES_SETUP simtool_straight)
  set_tests_properties(simtool.fit_no_excitation PROPERTIES FIXTURES_REQUIRED simtool_straight)
endif()
