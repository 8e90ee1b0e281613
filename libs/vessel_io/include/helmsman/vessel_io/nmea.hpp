#pragma once
// NMEA 0183 sentences from a GNSS receiver (the Emlid Reach streams them over TCP): GGA
// (fix, quality, satellites, HDOP), RMC (speed and course over ground), VTG. Parsing and,
// for the simulated receiver, formatting with the `*hh` checksum. Pure; never throws.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace helmsman::vessel_io {

// Longer than any sentence the receiver sends (the standard says 82 characters).
inline constexpr std::size_t kMaxSentenceBytes = 128;

enum class GgaQuality : int {
  kNoFix = 0,
  kGps = 1,
  kDgps = 2,
  kPps = 3,
  kRtkFixed = 4,
  kRtkFloat = 5,
  kDeadReckoning = 6,
};

// GGA quality numbers are not ordered by goodness (RTK float is 5, fixed 4): this ranks
// them 0 (unusable: none, dead reckoning, manual, simulated) .. 4 (RTK fixed).
enum class FixRank : int { kUnusable = 0, kGps = 1, kDgps = 2, kRtkFloat = 3, kRtkFixed = 4 };
FixRank fix_rank(int gga_quality);
std::optional<FixRank> parse_fix_rank(std::string_view text);  // gps|dgps|rtk_float|rtk_fixed
const char* to_string(FixRank r);

// 1-sigma horizontal position error per unit of HDOP of a GGA fix quality [m] (RTK fixed
// 0.02, float 0.3, otherwise 2.5).
double sigma_per_hdop_m(int gga_quality);

struct Gga {
  double utc_s_of_day = 0.0;   // [s] since 00:00 UTC
  bool has_position = false;   // false with quality 0 (empty fields)
  double latitude_deg = 0.0;   // + north
  double longitude_deg = 0.0;  // + east
  double altitude_m = 0.0;     // above mean sea level
  int quality = 0;             // GgaQuality
  int satellites = 0;
  double hdop = 99.0;
};

struct Rmc {
  double utc_s_of_day = 0.0;
  bool valid = false;  // status A
  double latitude_deg = 0.0, longitude_deg = 0.0;
  double speed_mps = 0.0;
  std::optional<double> course_rad;  // over ground, clockwise from true north; empty at rest
};

struct Vtg {
  double speed_mps = 0.0;
  std::optional<double> course_rad;
};

enum class NmeaFault {
  kNone,
  kTooLong,
  kNoStart,          // does not begin with '$'
  kMissingChecksum,  // no "*hh"
  kBadChecksum,
  kMalformed,    // a known sentence with wrong fields
  kUnsupported,  // a well-formed sentence of another type (GSA, GSV, ...): skipped
};
const char* to_string(NmeaFault f);

struct NmeaSentence {
  NmeaFault fault = NmeaFault::kNone;
  std::string type;  // "GGA", "RMC", ... (talker id stripped)
  std::variant<std::monostate, Gga, Rmc, Vtg> data;
};

// One sentence without its line end ("\r\n" stripped if present).
NmeaSentence parse_nmea(std::string_view sentence);

// The two hex digits of the XOR over the characters between '$' and '*'.
std::string nmea_checksum(std::string_view body);
// "$" + body + "*hh\r\n".
std::string nmea_sentence(std::string_view body);

struct FixReport {
  double utc_s_of_day = 0.0;
  double latitude_deg = 0.0, longitude_deg = 0.0, altitude_m = 0.0;
  int quality = 4;
  int satellites = 12;
  double hdop = 0.6;
  double speed_mps = 0.0;
  double course_rad = 0.0;  // [0, 2 pi)
  int day = 17, month = 12, year = 2026;
};
// What a receiver sends for one epoch: "$GNGGA...", "$GNRMC...", "$GNVTG..." lines.
std::string format_gga(const FixReport& f);
std::string format_rmc(const FixReport& f);
std::string format_vtg(const FixReport& f);

// Seconds of the day -> seconds of the day of `other` nearest it in the circle of 86400 s:
// the signed difference a - b in (-43200, 43200].
double time_of_day_difference_s(double a, double b);

}  // namespace helmsman::vessel_io
