# Vessel model identification from a run (pure: no DDS, no clock): the run folder's trace
# and commands as a record, the simulation-error fit on NLopt, the excitation trial that
# records a run to fit, and the fitted vessel file.
find_package(NLopt REQUIRED)

helmsman_library(vessel_fit
  SOURCES src/record.cpp src/fit.cpp src/excitation.cpp src/vessel_yaml.cpp
  PUBLIC helmsman::vessel helmsman::runfolder
  PRIVATE NLopt::nlopt yaml-cpp)

if(HELMSMAN_TESTS)
  # 2-8 s per fit in a release build, well over ten times that in the sanitizer (Debug) one.
  helmsman_test(vessel_fit_test SOURCES test/fit_test.cpp test/record_test.cpp
    LIBS helmsman::vessel_fit helmsman::runfolder SOURCE_DIR TIMEOUT 900)
endif()

helmsman_benchmark(vessel_fit_bench SOURCES bench/vessel_fit_bench.cpp
  LIBS helmsman::vessel_fit benchmark::benchmark SOURCE_DIR)
