#include "helmsman/vessel/params.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "helmsman/config/reader.hpp"
#include "test_support.hpp"

namespace hv = helmsman::vessel;
using helmsman::config::ConfigError;
using helmsman::config::Reader;

namespace {

std::string tito_text() {
  std::ifstream f(hv::test::repo_file("config/vessels/tito_neri.yaml"));
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

ConfigError parse_error(const std::string& yaml) {
  try {
    Reader r = Reader::from_string(yaml, "v.yaml");
    hv::parse_vessel_params(r);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", "", "");
}

}  // namespace

TEST(VesselParams, TitoNeriLoadsWithPublishedValues) {
  hv::VesselParams p = hv::test::tito_neri();
  EXPECT_DOUBLE_EQ(p.hull.mass.m_kg, 16.9);
  EXPECT_DOUBLE_EQ(p.hull.added_mass.y_vdot_kg, 1.2);  // [TB] value, see the file
  EXPECT_DOUBLE_EQ(p.hull.damping.d66_nms, 0.105);
  ASSERT_EQ(p.azimuths.size(), 2u);
  EXPECT_DOUBLE_EQ(p.azimuths[1].y_m, -0.075);
  EXPECT_DOUBLE_EQ(p.bow_thruster.thrust_per_pwm_n, 3.575);
  EXPECT_GE(p.integration_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(p.sensors.heading.rate_hz, 16.0);
}

TEST(VesselParams, PrimarySourceVariantDiffersOnlyInSwayAddedMass) {
  hv::VesselParams a = hv::test::tito_neri();
  hv::VesselParams b =
      hv::load_vessel_params(hv::test::repo_file("config/vessels/tito_neri_ras.yaml"));
  EXPECT_DOUBLE_EQ(b.hull.added_mass.y_vdot_kg, 49.2);
  EXPECT_DOUBLE_EQ(a.hull.damping.d22_ns_per_m, b.hull.damping.d22_ns_per_m);
}

TEST(VesselParams, UnknownKeyIsRejected) {
  auto e =
      parse_error(replace(tito_text(), "  d11_ns_per_m:", "  d12_ns_per_m: 1\n  d11_ns_per_m:"));
  EXPECT_EQ(e.key(), "damping.d12_ns_per_m");
}

TEST(VesselParams, OutOfRangeAndWrongTypeAreRejected) {
  auto neg = parse_error(replace(tito_text(), "m_kg: 16.9", "m_kg: -16.9"));
  EXPECT_EQ(neg.key(), "mass.m_kg");
  auto word = parse_error(replace(tito_text(), "max_speed_rps: 60.0", "max_speed_rps: fast"));
  EXPECT_EQ(word.key(), "azimuths[0].max_speed_rps");
  auto rate =
      parse_error(replace(tito_text(), "integration_rate_hz: 200", "integration_rate_hz: 10"));
  EXPECT_EQ(rate.key(), "integration_rate_hz");
}

TEST(VesselParams, IndefiniteDampingIsRejected) {
  auto e = parse_error(replace(tito_text(), "d26_ns: -1.0952", "d26_ns: -5.0"));
  EXPECT_EQ(e.key(), "damping.d26_ns");
}
