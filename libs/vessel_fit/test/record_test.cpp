// What a run must hold to be fitted, and the fitted vessel file.
#include "helmsman/vessel_fit/record.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../../vessel/test/test_support.hpp"
#include "helmsman/config/reader.hpp"
#include "helmsman/vessel_fit/excitation.hpp"
#include "helmsman/vessel_fit/vessel_yaml.hpp"

namespace hf = helmsman::vessel_fit;
namespace hv = helmsman::vessel;
using helmsman::vessel::test::tito_neri;

namespace {

hf::ExcitationSettings short_trial() {
  hf::ExcitationSettings s;
  s.duration_s = 40.0;  // surge steps and the zig-zag's start
  return s;
}

// The message of the FitInputError record_from_run throws ("" when it does not).
std::string refusal(const helmsman::runfolder::RunFolder& run) {
  try {
    hf::record_from_run(run, tito_neri());
  } catch (const hf::FitInputError& e) {
    return e.what();
  }
  return "";
}

void set_column(helmsman::runfolder::RunFolder& run, std::size_t col, double value) {
  for (auto& row : run.actuators.values) row[col] = value;
}

}  // namespace

TEST(VesselFitRecord, TakesTheTrialsPosesAndSetPoints) {
  const auto run = hf::excitation_run(tito_neri(), short_trial());
  const hf::ManoeuvreRecord r = hf::record_from_run(run, tito_neri());
  ASSERT_EQ(r.poses.size(), run.trace.size());
  ASSERT_EQ(r.commands.size(), run.actuators.t_s.size());
  EXPECT_EQ(r.azimuth_driven, (std::vector<bool>{true, true}));
  EXPECT_FALSE(r.bow_driven);  // the bow pulses come later in the schedule
  const double t = 20.0;       // second surge leg: both azimuths at 40 rev/s, angle 0
  const auto& c = r.commands[static_cast<std::size_t>(t * 20.0)];
  EXPECT_DOUBLE_EQ(c.t_s, t);
  EXPECT_DOUBLE_EQ(c.command.azimuths[1].speed_rps, 40.0);
  EXPECT_DOUBLE_EQ(c.command.azimuths[1].angle_rad, 0.0);
}

TEST(VesselFitRecord, AnUnknownActuatorValueKeepsTheSetPoint) {
  auto run = hf::excitation_run(tito_neri(), short_trial());
  run.actuators.values[400][2] = std::nullopt;  // port speed at t = 20 s
  const hf::ManoeuvreRecord r = hf::record_from_run(run, tito_neri());
  EXPECT_DOUBLE_EQ(r.commands[400].command.azimuths[1].speed_rps,
                   r.commands[399].command.azimuths[1].speed_rps);
}

TEST(VesselFitRecord, RefusesMissingFilesAndColumns) {
  auto run = hf::excitation_run(tito_neri(), short_trial());
  auto no_trace = run;
  no_trace.present = {"actuators"};
  EXPECT_NE(refusal(no_trace).find("no trace.csv"), std::string::npos);
  auto no_actuators = run;
  no_actuators.present = {"trace"};
  EXPECT_NE(refusal(no_actuators).find("no actuators.csv"), std::string::npos);
  auto renamed = run;
  renamed.actuators.names[2] = "left_speed_rps";
  EXPECT_NE(refusal(renamed).find("no column 'port_speed_rps'"), std::string::npos);
  auto short_run = run;
  short_run.trace.resize(10);
  EXPECT_NE(refusal(short_run).find("trace.csv has 10 samples"), std::string::npos);
  EXPECT_EQ(refusal(run), "");
}

TEST(VesselFitRecord, RefusesARunWithoutExcitation) {
  auto run = hf::excitation_run(tito_neri(), short_trial());
  auto idle = run;
  for (std::size_t col = 0; col < 5; ++col) set_column(idle, col, 0.0);
  EXPECT_NE(refusal(idle).find("no excitation: no azimuth"), std::string::npos);
  auto steady = run;
  for (std::size_t col = 0; col < 5; ++col) set_column(steady, col, col % 2 == 0 ? 20.0 : 0.0);
  EXPECT_NE(refusal(steady).find("never change"), std::string::npos);
  auto straight = run;  // surge steps only, never a turn
  for (auto& s : straight.trace) s.psi_rad = 0.0;
  EXPECT_NE(refusal(straight).find("heading never changes"), std::string::npos);
}

TEST(VesselFitRecord, TheFittedVesselFileLoadsWithTheFittedValues) {
  const std::string path = std::string(HELMSMAN_SOURCE_DIR) + "/config/vessels/tito_neri.yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  hv::VesselParams fitted = tito_neri();
  fitted.hull.damping.d11_ns_per_m = 3.123456789;
  fitted.hull.damping.n_rr_nms2 = 0.5;
  fitted.hull.added_mass.y_vdot_kg = 2.0;
  fitted.azimuths[1].thrust_coefficient_ns2 = 0.0011;
  fitted.bow_thruster.thrust_per_pwm_n = 3.0;
  const std::string yaml = hf::fitted_vessel_yaml(text.str(), fitted, "fitted\nfrom a test");
  EXPECT_EQ(yaml.rfind("# fitted\n# from a test\n", 0), 0u);
  auto reader = helmsman::config::Reader::from_string(yaml, "fitted.yaml");
  const hv::VesselParams back = hv::parse_vessel_params(reader);
  EXPECT_DOUBLE_EQ(back.hull.damping.d11_ns_per_m, 3.12345679);  // 9 significant digits
  EXPECT_DOUBLE_EQ(back.hull.damping.n_rr_nms2, 0.5);
  EXPECT_DOUBLE_EQ(back.hull.added_mass.y_vdot_kg, 2.0);
  EXPECT_DOUBLE_EQ(back.azimuths[0].thrust_coefficient_ns2, 0.0009752);
  EXPECT_DOUBLE_EQ(back.azimuths[1].thrust_coefficient_ns2, 0.0011);
  EXPECT_DOUBLE_EQ(back.bow_thruster.thrust_per_pwm_n, 3.0);
  EXPECT_DOUBLE_EQ(back.sensors.gnss.position_noise_m, 0.02);  // the rest as it was
  EXPECT_THROW(hf::fitted_vessel_yaml("[1, 2]", fitted, ""), std::runtime_error);
}
