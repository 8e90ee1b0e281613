# The run folder (docs/run-folder.md; pure: no DDS, no clock): its records, the column
# table, the batch writer (lockstep runs), the streaming writer (the evaluation service)
# and the strict reader (the report).
helmsman_library(runfolder
  SOURCES src/format.cpp src/csv.cpp src/read.cpp src/batch_writer.cpp src/stream_writer.cpp
  PUBLIC nlohmann_json::nlohmann_json)

if(HELMSMAN_TESTS)
  helmsman_test(runfolder_test SOURCES test/runfolder_test.cpp test/writers_test.cpp
    LIBS helmsman::runfolder)
  target_include_directories(runfolder_test PRIVATE test)
endif()

# libFuzzer target (preset fuzz, clang): the run-folder reader.
if(HELMSMAN_FUZZ)
  helmsman_fuzz(run_folder LIBS helmsman::runfolder)
endif()
