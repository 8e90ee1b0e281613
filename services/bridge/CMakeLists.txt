# helmsman-bridge: the live view, a Foxglove WebSocket server (websocketpp on Boost.Asio).
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
find_package(Boost REQUIRED)
find_package(Threads REQUIRED)
helmsman_service(bridge CORE_SOURCES src/protocol.cpp src/settings.cpp
  CORE_LIBS helmsman::config helmsman::contract nlohmann_json::nlohmann_json
  SOURCES src/main.cpp src/bridge_service.cpp src/live_server.cpp)
# websocketpp 0.8 uses template-ids as constructor names, which C++20 rejects.
set_source_files_properties(src/live_server.cpp PROPERTIES COMPILE_OPTIONS -std=gnu++17)
target_include_directories(helmsman-bridge SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR})
target_link_libraries(helmsman-bridge PRIVATE spdlog::spdlog Boost::headers Threads::Threads)

if(HELMSMAN_TESTS)
  helmsman_test(bridge_protocol_test SOURCES test/protocol_test.cpp
    LIBS helmsman_bridge_service)
endif()
