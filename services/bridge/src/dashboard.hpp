#pragma once
// The web dashboard's data: GET /state answers this JSON, made from the LivePicture at the
// scene rate. Pure. Positions are NED [m] as [north, east]; a service's age is the time since
// its last heartbeat reached the bridge [s].
//   {"stamp_ns", "own": {"x","y","psi","u","v","r","speed"} | null, "track": [[x,y],...],
//    "obstacles": [{"id","kind","outline","margin"}], "plan": {"id","mode","points"},
//    "reference": [x,y] | null, "mission": {"goal","margin","goal_tolerance"} | null,
//    "control": {"mode","controller","cross_track","heading_error","speed_error"} | null,
//    "services": [{"name","state","host","pid","uptime","warnings","errors","age"}],
//    "plots": [[t_s (0 = newest, negative before), heading_rad, speed_mps, cross_track_m|null]],
//    "verdict": "running" | "succeeded" | "failed: ..." | ""}
#include <cstdint>
#include <string>

#include "live_picture.hpp"

namespace helmsman::bridge_service {

std::string dashboard_state(const LivePicture& picture, std::int64_t stamp_ns,
                            std::int64_t steady_now_ns);

}  // namespace helmsman::bridge_service
