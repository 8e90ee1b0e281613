// Static checks of the compose files in deploy/: every service runs a helmsman executable
// that exists in services/, with flags that executable accepts and config files that exist
// in config/ (the images carry config/ as their working directory), and the DDS settings
// of all services agree: one domain, and every service's discovery peers reach the host
// (or container) of every other service. No container runtime is needed.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace helmsman::deploycheck {

using Env = std::map<std::string, std::string>;

// A compose file that cannot be checked at all (unparsable YAML, required variable unset).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Compose variable interpolation: $$, $NAME, ${NAME}, ${NAME:-default}, ${NAME-default},
// ${NAME:?message}, ${NAME?message}. Unset without a default is empty, as in compose;
// the :? and ? forms throw InputError naming the variable.
std::string interpolate(const std::string& text, const Env& env);

// The command-line flags an executable accepts: flag name -> takes a value.
using Flags = std::map<std::string, bool>;

// Parses the options of a `--help` text ("  --config FILE ...", "[--domain N]").
Flags parse_help_flags(const std::string& help_text);

struct Context {
  std::filesystem::path root;  // source tree: services/<name>/, config/
  // Flags of an executable (e.g. from running it with --help); nullopt: not built.
  std::function<std::optional<Flags>(const std::string& executable)> flags_of;
  Env env;  // environment for interpolation
};

struct Finding {
  std::string service;  // empty: the file as a whole
  std::string message;
};

// All findings for one compose file; an empty list means the file passed. Throws
// InputError when the text is not a compose file that can be checked.
std::vector<Finding> check_compose(const std::string& text, const std::string& file_name,
                                   const Context& context);

// What a compose runtime would start for each service, interpolated: for running a file's
// services with plain `podman run` where the compose tool cannot (host networking under
// podman-compose 1.0.3). Throws InputError like check_compose.
struct ServiceLaunch {
  std::string image;
  std::vector<std::string> command;
  Env environment;
  std::string network_mode;  // empty: the file's networks
  std::string ipc;           // empty: private
};
std::map<std::string, ServiceLaunch> service_launches(const std::string& text,
                                                      const std::string& file_name, const Env& env);

}  // namespace helmsman::deploycheck
