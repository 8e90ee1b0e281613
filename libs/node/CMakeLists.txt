# The service skeleton: CLI, strict config, logging, lifecycle + heartbeat, signals.
helmsman_library(node
  SOURCES src/run.cpp src/options.cpp src/diagnostics.cpp src/wire_tap.cpp
  PUBLIC helmsman::bus helmsman::config helmsman::support spdlog::spdlog
  PRIVATE helmsman::cli)
