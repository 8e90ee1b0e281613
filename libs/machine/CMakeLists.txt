# What a benchmark ran on (CPU model, cores), shared by every bench command.
add_library(helmsman_machine src/machine.cpp)
add_library(helmsman::machine ALIAS helmsman_machine)
target_include_directories(helmsman_machine PUBLIC include)
helmsman_warnings(helmsman_machine)
