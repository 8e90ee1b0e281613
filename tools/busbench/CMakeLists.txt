add_executable(helmsman-busbench main.cpp)
target_link_libraries(helmsman-busbench PRIVATE helmsman::bus helmsman::machine
  nlohmann_json::nlohmann_json)
helmsman_warnings(helmsman-busbench)
