helmsman_library(config SOURCES src/reader.cpp src/fields.cpp src/shipped.cpp PUBLIC yaml-cpp)
# The shipped configuration, the last place a relative file name is looked up (overridden by
# $HELMSMAN_CONFIG_DIR, e.g. for an installed copy).
set_source_files_properties(src/shipped.cpp PROPERTIES COMPILE_DEFINITIONS
  HELMSMAN_SHIPPED_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

if(HELMSMAN_TESTS)
  helmsman_test(config_test SOURCES test/reader_test.cpp test/fields_test.cpp
    LIBS helmsman::config)
endif()

# libFuzzer target (preset fuzz, clang): the strict YAML reader (every accessor on every key).
if(HELMSMAN_FUZZ)
  helmsman_fuzz(config LIBS helmsman::config)
endif()
