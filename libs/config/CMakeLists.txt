add_library(helmsman_config src/reader.cpp)
add_library(helmsman::config ALIAS helmsman_config)
target_include_directories(helmsman_config PUBLIC include)
target_link_libraries(helmsman_config PUBLIC yaml-cpp)
helmsman_warnings(helmsman_config)

if(HELMSMAN_TESTS)
  helmsman_test(config_test SOURCES test/reader_test.cpp LIBS helmsman::config)
endif()
