add_executable(helmsman-status main.cpp)
target_link_libraries(helmsman-status PRIVATE helmsman::bus nlohmann_json::nlohmann_json)
helmsman_warnings(helmsman-status)
