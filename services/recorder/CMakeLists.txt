# helmsman-recorder: contract topics into MCAP (libs/recording) as serialized on the wire.
helmsman_service(recorder CORE_SOURCES src/session.cpp
  CORE_LIBS helmsman::recording helmsman::config
  SOURCES src/main.cpp src/recorder_service.cpp)
target_link_libraries(helmsman-recorder PRIVATE spdlog::spdlog)

if(HELMSMAN_TESTS)
  helmsman_test(recorder_session_test SOURCES test/session_test.cpp
    LIBS helmsman_recorder_service)
endif()
