# helmsman-perception: the thin DDS node over libs/perception.
helmsman_service(perception CORE_SOURCES src/convert.cpp src/settings.cpp src/frame_stream.cpp
  CORE_LIBS helmsman::bus helmsman::perception helmsman::perception_config helmsman::config
  SOURCES src/main.cpp src/perception_service.cpp)

if(HELMSMAN_TESTS)
  helmsman_test(perception_unit_test
    SOURCES test/convert_test.cpp test/settings_test.cpp test/latest_slot_test.cpp
      test/frame_stream_test.cpp
    LIBS helmsman_perception_service SOURCE_DIR)
endif()
