# helmsman-bridge: the live view, a Foxglove WebSocket server (websocketpp on Boost.Asio),
# its 3D scene and map fix, and the web dashboard over HTTP on the same port.
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
find_package(Boost REQUIRED)
find_package(Threads REQUIRED)

# The vendored Foxglove IDL (idl/foxglove/) in dependency order, #include lines removed:
# the omgidl schema of /scene and /location.
set(_foxglove_types Color Duration KeyValuePair LineType Point3 PositionCovarianceType
  Quaternion Time Vector3 Pose ArrowPrimitive CubePrimitive CylinderPrimitive LinePrimitive
  ModelPrimitive SpherePrimitive TextPrimitive TriangleListPrimitive SceneEntityDeletionType
  SceneEntityDeletion SceneEntity SceneUpdate LocationFix)
set(FOXGLOVE_IDL_TEXT "")
foreach(_type IN LISTS _foxglove_types)
  set(_file ${PROJECT_SOURCE_DIR}/idl/foxglove/${_type}.idl)
  file(READ ${_file} _text)
  string(REGEX REPLACE "(^|\n)#[^\n]*" "\\1" _text "${_text}")
  string(APPEND FOXGLOVE_IDL_TEXT "${_text}\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_file})
endforeach()
configure_file(src/foxglove_idl.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/foxglove_idl.cpp @ONLY)

helmsman_service(bridge
  CORE_SOURCES src/protocol.cpp src/settings.cpp src/live_picture.cpp src/convert.cpp
    src/scene.cpp src/foxglove_cdr.cpp src/dashboard.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/foxglove_idl.cpp
  CORE_LIBS helmsman::config helmsman::contract helmsman::bus helmsman::geometry
    helmsman::vessel_io_config nlohmann_json::nlohmann_json
  SOURCES src/main.cpp src/bridge_service.cpp src/live_server.cpp)
# websocketpp 0.8 uses template-ids as constructor names, which C++20 rejects.
set_source_files_properties(src/live_server.cpp PROPERTIES COMPILE_OPTIONS -std=gnu++17)
target_include_directories(helmsman-bridge SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR})
target_link_libraries(helmsman-bridge PRIVATE spdlog::spdlog Boost::headers Threads::Threads)

if(HELMSMAN_TESTS)
  helmsman_test(bridge_protocol_test SOURCES test/protocol_test.cpp
    LIBS helmsman_bridge_service SOURCE_DIR)
  helmsman_test(bridge_scene_test SOURCES test/scene_test.cpp LIBS helmsman_bridge_service
    nlohmann_json::nlohmann_json SOURCE_DIR)
endif()

helmsman_benchmark(bridge_scene_bench SOURCES bench/scene_bench.cpp
  LIBS helmsman_bridge_service benchmark::benchmark)
