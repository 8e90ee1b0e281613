#pragma once
// The 22 Imazu encounter situations (libs/scenario imazu.hpp) as scenario files.
#include <string>

#include "helmsman/scenario/imazu.hpp"

namespace helmsman::scenariotool {

using scenario::ImazuParams;

// The scenario file of situation 1..22; `command` is the generator's command line, for the
// file's header.
std::string imazu_yaml(int situation, const ImazuParams& p, const std::string& command);
std::string imazu_file_name(int situation);  // imazu_01.yaml ...

// helmsman-scenario imazu [...]: writes (or with --check compares) the files. argv[0] is
// "imazu". Returns the exit code.
int imazu_main(int argc, char** argv);

}  // namespace helmsman::scenariotool
