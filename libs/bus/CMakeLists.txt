# Typed Fast DDS layer for the services (QoS from the contract, events surfaced).
add_library(helmsman_bus src/participant.cpp src/qos.cpp)
add_library(helmsman::bus ALIAS helmsman_bus)
target_include_directories(helmsman_bus PUBLIC include)
target_link_libraries(helmsman_bus PUBLIC helmsman::contract helmsman::msgs_fastdds)
helmsman_warnings(helmsman_bus)
