#pragma once
// foxglove.SceneUpdate and foxglove.LocationFix as CDR, written by hand: little-endian plain
// CDR (XCDR1, encapsulation CDR_LE, 8-byte primitives aligned to 8 from the body's start, no
// member headers), the members in the order of idl/foxglove/*.idl. LocationFix's @optional
// members are written as present, as @foxglove/omgidl-serialization reads plain CDR.
#include <cstdint>
#include <string_view>
#include <vector>

#include "scene.hpp"

namespace helmsman::bridge_service {

std::vector<std::uint8_t> encode(const foxglove::SceneUpdate& update);
std::vector<std::uint8_t> encode(const foxglove::LocationFix& fix);

// The vendored IDL (idl/foxglove/, #include lines removed, in dependency order): the omgidl
// schema of the /scene and /location channels.
std::string_view foxglove_idl_text();

}  // namespace helmsman::bridge_service
