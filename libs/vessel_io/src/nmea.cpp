#include "helmsman/vessel_io/nmea.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "helmsman/support/enum_table.hpp"
#include "text.hpp"

namespace helmsman::vessel_io {
namespace {

constexpr double kKnotMps = 1852.0 / 3600.0;

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// hhmmss(.ss) -> seconds of the day.
std::optional<double> utc_time(std::string_view s) {
  if (s.size() < 6) return std::nullopt;
  const auto h = text::integer(s.substr(0, 2)), m = text::integer(s.substr(2, 2));
  const auto sec = text::number(s.substr(4));
  if (!h || !m || !sec || *h > 23 || *m > 59 || *sec < 0.0 || *sec >= 61.0) return std::nullopt;
  return *h * 3600.0 + *m * 60.0 + *sec;
}

// (d)ddmm.mmmm + hemisphere -> signed degrees.
std::optional<double> angle(std::string_view value, std::string_view hemisphere, int degree_digits,
                            char positive, char negative) {
  if (value.size() < static_cast<std::size_t>(degree_digits) + 2 || hemisphere.size() != 1) {
    return std::nullopt;
  }
  const auto deg = text::integer(value.substr(0, degree_digits));
  const auto min = text::number(value.substr(degree_digits));
  if (!deg || !min || *min < 0.0 || *min >= 60.0) return std::nullopt;
  const double v = *deg + *min / 60.0;
  if (v > (degree_digits == 2 ? 90.0 : 180.0)) return std::nullopt;
  if (hemisphere[0] == positive) return v;
  if (hemisphere[0] == negative) return -v;
  return std::nullopt;
}

std::optional<double> course(std::string_view s) {
  if (s.empty()) return std::nullopt;
  const auto v = text::number(s);
  if (!v) return std::nullopt;
  return *v * std::numbers::pi / 180.0;
}

NmeaSentence fault(NmeaFault f, std::string type = "") {
  NmeaSentence n;
  n.fault = f;
  n.type = std::move(type);
  return n;
}

NmeaSentence gga(const std::vector<std::string_view>& f) {
  if (f.size() < 15) return fault(NmeaFault::kMalformed, "GGA");
  Gga g;
  const auto t = utc_time(f[1]);
  const auto q = text::integer(f[6]);
  if (!t || !q || *q < 0 || *q > 8) return fault(NmeaFault::kMalformed, "GGA");
  g.utc_s_of_day = *t;
  g.quality = *q;
  g.satellites = text::integer(f[7]).value_or(0);
  g.hdop = text::number(f[8]).value_or(99.0);
  if (g.quality != 0) {
    const auto lat = angle(f[2], f[3], 2, 'N', 'S'), lon = angle(f[4], f[5], 3, 'E', 'W');
    if (!lat || !lon) return fault(NmeaFault::kMalformed, "GGA");
    g.has_position = true;
    g.latitude_deg = *lat;
    g.longitude_deg = *lon;
    g.altitude_m = text::number(f[9]).value_or(0.0);
  }
  return {NmeaFault::kNone, "GGA", g};
}

NmeaSentence rmc(const std::vector<std::string_view>& f) {
  if (f.size() < 10) return fault(NmeaFault::kMalformed, "RMC");
  Rmc r;
  const auto t = utc_time(f[1]);
  if (!t || (f[2] != "A" && f[2] != "V")) return fault(NmeaFault::kMalformed, "RMC");
  r.utc_s_of_day = *t;
  r.valid = f[2] == "A";
  if (r.valid) {
    const auto lat = angle(f[3], f[4], 2, 'N', 'S'), lon = angle(f[5], f[6], 3, 'E', 'W');
    const auto speed = text::number(f[7]);
    if (!lat || !lon || !speed) return fault(NmeaFault::kMalformed, "RMC");
    r.latitude_deg = *lat;
    r.longitude_deg = *lon;
    r.speed_mps = *speed * kKnotMps;
    r.course_rad = course(f[8]);
  }
  return {NmeaFault::kNone, "RMC", r};
}

NmeaSentence vtg(const std::vector<std::string_view>& f) {
  if (f.size() < 9) return fault(NmeaFault::kMalformed, "VTG");
  Vtg v;
  const auto knots = text::number(f[5]);
  if (!knots) return fault(NmeaFault::kMalformed, "VTG");
  v.speed_mps = *knots * kKnotMps;
  v.course_rad = course(f[1]);
  return {NmeaFault::kNone, "VTG", v};
}

}  // namespace

namespace {
constexpr std::array kFixRankNames{"unusable", "gps", "dgps", "rtk_float", "rtk_fixed"};
static_assert(support::covers<FixRank::kRtkFixed>(kFixRankNames));
// Indexed by GGA quality 0..5 (6 dead reckoning, 7 manual, 8 simulated: unusable).
constexpr std::array kRankOfQuality{FixRank::kUnusable, FixRank::kGps,      FixRank::kDgps,
                                    FixRank::kDgps,     FixRank::kRtkFixed, FixRank::kRtkFloat};
constexpr std::array kFaultNames{"none",         "too_long",  "no_start",   "missing_checksum",
                                 "bad_checksum", "malformed", "unsupported"};
static_assert(support::covers<NmeaFault::kUnsupported>(kFaultNames));
}  // namespace

double sigma_per_hdop_m(int quality) {
  if (quality == static_cast<int>(GgaQuality::kRtkFixed)) return 0.02;
  if (quality == static_cast<int>(GgaQuality::kRtkFloat)) return 0.3;
  return 2.5;
}

FixRank fix_rank(int q) { return support::lookup(kRankOfQuality, q, FixRank::kUnusable); }

std::optional<FixRank> parse_fix_rank(std::string_view t) {
  const auto rank = support::find_name<FixRank>(kFixRankNames, t);
  if (rank == FixRank::kUnusable) return std::nullopt;  // not a minimum to configure
  return rank;
}

const char* to_string(FixRank r) { return support::lookup(kFixRankNames, r, "unusable"); }

const char* to_string(NmeaFault f) { return support::lookup(kFaultNames, f, "unknown"); }

std::string nmea_checksum(std::string_view body) {
  unsigned sum = 0;
  for (const char c : body) sum ^= static_cast<unsigned char>(c);
  char buf[3];
  std::snprintf(buf, sizeof buf, "%02X", sum & 0xffu);
  return buf;
}

std::string nmea_sentence(std::string_view body) {
  return "$" + std::string(body) + "*" + nmea_checksum(body) + "\r\n";
}

NmeaSentence parse_nmea(std::string_view s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  if (s.size() > kMaxSentenceBytes) return fault(NmeaFault::kTooLong);
  if (s.empty() || s.front() != '$' || !text::printable(s)) return fault(NmeaFault::kNoStart);
  const auto star = s.rfind('*');
  if (star == std::string_view::npos || star + 3 != s.size()) {
    return fault(NmeaFault::kMissingChecksum);
  }
  const std::string_view body = s.substr(1, star - 1);
  const int hi = hex_value(s[star + 1]), lo = hex_value(s[star + 2]);
  unsigned sum = 0;
  for (const char c : body) sum ^= static_cast<unsigned char>(c);
  if (hi < 0 || lo < 0 || static_cast<unsigned>(hi * 16 + lo) != (sum & 0xffu)) {
    return fault(NmeaFault::kBadChecksum);
  }
  const auto f = text::split(body, ',');
  if (f[0].size() != 5) return fault(NmeaFault::kMalformed);
  const std::string type(f[0].substr(2));  // after the talker id (GP, GN, GL, ...)
  if (type == "GGA") return gga(f);
  if (type == "RMC") return rmc(f);
  if (type == "VTG") return vtg(f);
  return fault(NmeaFault::kUnsupported, type);
}

namespace {

std::string hhmmss(double s_of_day) {
  const double wrapped = std::fmod(std::fmod(s_of_day, 86400.0) + 86400.0, 86400.0);
  const int centis = static_cast<int>(std::llround(wrapped * 100.0)) % 8'640'000;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d%02d%02d.%02d", centis / 360000, centis / 6000 % 60,
                centis / 100 % 60, centis % 100);
  return buf;
}

std::string ddmm(double deg, int degree_digits, char positive, char negative) {
  const double a = std::abs(deg);
  int d = static_cast<int>(a);
  double m = (a - d) * 60.0;
  if (m >= 59.9999999995) {  // would print as 60.0000000
    ++d;
    m = 0.0;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*d%010.7f,%c", degree_digits, d, m,
                deg < 0.0 ? negative : positive);
  return buf;
}

}  // namespace

std::string format_gga(const FixReport& f) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "GNGGA,%s,%s,%s,%d,%02d,%.1f,%.3f,M,47.000,M,1.0,0000",
                hhmmss(f.utc_s_of_day).c_str(), ddmm(f.latitude_deg, 2, 'N', 'S').c_str(),
                ddmm(f.longitude_deg, 3, 'E', 'W').c_str(), f.quality, f.satellites, f.hdop,
                f.altitude_m);
  return nmea_sentence(buf);
}

std::string format_rmc(const FixReport& f) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "GNRMC,%s,A,%s,%s,%.3f,%.2f,%02d%02d%02d,,,R",
                hhmmss(f.utc_s_of_day).c_str(), ddmm(f.latitude_deg, 2, 'N', 'S').c_str(),
                ddmm(f.longitude_deg, 3, 'E', 'W').c_str(), f.speed_mps / kKnotMps,
                f.course_rad * 180.0 / std::numbers::pi, f.day, f.month, f.year % 100);
  return nmea_sentence(buf);
}

std::string format_vtg(const FixReport& f) {
  char buf[128];
  const double knots = f.speed_mps / kKnotMps;
  std::snprintf(buf, sizeof buf, "GNVTG,%.2f,T,,M,%.3f,N,%.3f,K,R",
                f.course_rad * 180.0 / std::numbers::pi, knots, f.speed_mps * 3.6);
  return nmea_sentence(buf);
}

double time_of_day_difference_s(double a, double b) {
  double d = std::fmod(a - b, 86400.0);
  if (d > 43200.0) d -= 86400.0;
  if (d <= -43200.0) d += 86400.0;
  return d;
}

}  // namespace helmsman::vessel_io
