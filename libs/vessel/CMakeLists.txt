find_package(Eigen3 REQUIRED NO_MODULE)

add_library(helmsman_vessel
  src/params.cpp
  src/fossen_model.cpp
  src/actuators.cpp
  src/environment.cpp
  src/sensors.cpp
  src/simulator.cpp
  src/nomoto.cpp
  src/manoeuvres.cpp)
add_library(helmsman::vessel ALIAS helmsman_vessel)
target_include_directories(helmsman_vessel PUBLIC include)
target_link_libraries(helmsman_vessel PUBLIC helmsman::config helmsman::scenario Eigen3::Eigen)
helmsman_warnings(helmsman_vessel)

if(HELMSMAN_TESTS)
  helmsman_test(vessel_test
    SOURCES test/model_test.cpp test/actuator_test.cpp test/params_test.cpp
            test/environment_sensor_test.cpp test/identification_test.cpp
    LIBS helmsman::vessel)
  target_compile_definitions(vessel_test PRIVATE HELMSMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(HELMSMAN_BENCHMARKS)
  add_executable(vessel_bench bench/vessel_bench.cpp)
  helmsman_warnings(vessel_bench)
  target_link_libraries(vessel_bench PRIVATE helmsman::vessel benchmark::benchmark)
  target_compile_definitions(vessel_bench PRIVATE HELMSMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
