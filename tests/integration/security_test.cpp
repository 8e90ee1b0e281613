// DDS Security over real processes: helmsman-simulator joins with its role's credentials
// (./helmsman security init, dds.security in its config) and the tests act as the other
// roles. A participant without credentials is never matched and cannot move the hull; a
// valid certificate without the grant for thruster_command cannot make that writer; a
// tampered or missing credential file stops the service at start with a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "helmsman/bus/participant.hpp"
#include "process.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// One set of credentials for the whole test program, made by the real command.
const std::string& credentials() {
  static const std::string dir = [] {
    const std::string d = temp_path("security");
    std::filesystem::remove_all(d);
    ChildProcess init({"/usr/bin/env", "HELMSMAN_BUILD_DIR=" HELMSMAN_BINARY_DIR,
                       HELMSMAN_SOURCE_DIR "/helmsman", "security", "init", d});
    EXPECT_EQ(init.wait_for_exit(60s), 0) << "./helmsman security init failed";
    return d;
  }();
  return dir;
}

bus::ParticipantConfig secured(int domain, const std::string& dir, std::string identity = "") {
  bus::ParticipantConfig c = on_domain(domain);
  c.security = {true, dir, std::move(identity)};
  return c;
}

// The own ship's latest ground truth as the evaluation role sees it.
class Truth {
 public:
  explicit Truth(bus::Participant& p)
      : reader_(p.reader<msg::VesselState>("helmsman/truth/vessels",
                                           [this](const msg::VesselState& s, const auto&) {
                                             if (s.vessel_id() != "own") return;
                                             std::lock_guard lock(m_);
                                             last_ = s;
                                           })) {}
  std::optional<msg::VesselState> last() const {
    std::lock_guard lock(m_);
    return last_;
  }

 private:
  mutable std::mutex m_;
  std::optional<msg::VesselState> last_;
  bus::Reader<msg::VesselState> reader_;
};

double distance(const msg::VesselState& a, const msg::VesselState& b) {
  return std::hypot(a.pose().x() - b.pose().x(), a.pose().y() - b.pose().y());
}

// The simulator with the given credentials directory (and its stderr).
std::vector<std::string> secured_simulator(int domain, const std::string& dir,
                                           const std::string& config_name) {
  const std::string config = write_file(config_name, "camera: {enabled: false}\n");
  return {HELMSMAN_SIMULATOR,
          "--domain",
          std::to_string(domain),
          "--config",
          config,
          "--log-level",
          "warn",
          "--set",
          "dds.security.enable=true",
          "--set",
          "dds.security.dir=" + dir};
}

// Full-ahead commands at 20 Hz for `duration`; returns the writer's matches at the end.
int stream_thrust(bus::Writer<msg::ThrusterCommand>& w, std::chrono::milliseconds duration) {
  msg::ThrusterCommand c;
  c.vessel_id("own");
  c.starboard().propeller_speed(30.0);
  c.port().propeller_speed(30.0);
  const auto end = Clock::now() + duration;
  for (std::uint64_t seq = 0; Clock::now() < end; ++seq) {
    c.header().seq(seq);
    w.write(c);
    std::this_thread::sleep_for(50ms);
  }
  return w.matched();
}

TEST(Security, ParticipantWithoutCredentialsIsNotMatchedAndTheHullDoesNotMove) {
  const std::string& dir = credentials();
  const int domain = test_domain(0);
  const std::string log = temp_path("sim_unauth.txt");
  bus::Participant evaluation(secured(domain, dir), contract::embedded(), "evaluation", nullptr);
  Truth truth(evaluation);
  ChildProcess sim(secured_simulator(domain, dir, "sim_unauth.yaml"), log);
  ASSERT_TRUE(eventually([&] { return truth.last().has_value(); }, 20s)) << read_file(log);

  // An intruder on the same domain, no credentials, as the contract's control role.
  bus::Participant intruder(on_domain(domain), contract::embedded(), "control", nullptr);
  auto forged = intruder.writer<msg::ThrusterCommand>("helmsman/thruster_command");
  int states_heard = 0;
  auto states = intruder.reader<msg::VesselState>(
      "helmsman/vessel_state", [&](const auto&, const auto&) { ++states_heard; });
  const auto before = *truth.last();
  EXPECT_EQ(stream_thrust(forged, 3s), 0) << "the secured simulator matched an intruder";
  EXPECT_EQ(states.matched(), 0);
  EXPECT_EQ(states_heard, 0) << "an intruder read the encrypted vessel_state";
  const auto after = *truth.last();
  EXPECT_LT(distance(before, after), 0.02) << "the intruder's thrust moved the hull";
  EXPECT_LT(std::abs(after.u()), 0.01);

  // The same commands from control with its credentials do move it (so the check above
  // can fail).
  bus::Participant control(secured(domain, dir), contract::embedded(), "control", nullptr);
  auto commands = control.writer<msg::ThrusterCommand>("helmsman/thruster_command");
  ASSERT_TRUE(eventually([&] { return commands.matched() > 0; }, 10s)) << read_file(log);
  EXPECT_GT(stream_thrust(commands, 3s), 0);
  EXPECT_GT(distance(after, *truth.last()), 0.15) << "secured thrust did not move the hull";
  EXPECT_EQ(sim.stop(), 0) << read_file(log);
}

TEST(Security, ValidCertificateWithoutThePermissionCannotPublishThrusterCommand) {
  const std::string& dir = credentials();
  const int domain = test_domain(1);
  // Guidance's own certificate and permissions, claiming control's role in the contract:
  // the bus lets it ask for the writer, DDS Security refuses to make it.
  bus::Participant impostor(secured(domain, dir, "guidance"), contract::embedded(), "control",
                            nullptr);
  EXPECT_THROW(impostor.writer<msg::ThrusterCommand>("helmsman/thruster_command"),
               std::runtime_error);
  // Monitor may subscribe thruster_command but not publish it.
  bus::Participant monitor(secured(domain, dir, "monitor"), contract::embedded(), "control",
                           nullptr);
  EXPECT_THROW(monitor.writer<msg::ThrusterCommand>("helmsman/thruster_command"),
               std::runtime_error);
  // Control's own credentials: the same call succeeds.
  bus::Participant control(secured(domain, dir), contract::embedded(), "control", nullptr);
  EXPECT_NO_THROW(control.writer<msg::ThrusterCommand>("helmsman/thruster_command"));
}

// A copy of the credentials with `edit` applied to one file.
std::string edited_copy(const std::string& name, const std::string& file,
                        const std::function<void(std::string&)>& edit) {
  const std::string copy = temp_path(name);
  std::filesystem::remove_all(copy);
  std::filesystem::copy(credentials(), copy, std::filesystem::copy_options::recursive);
  std::string text = read_file(copy + "/" + file);
  edit(text);
  std::ofstream(copy + "/" + file, std::ios::trunc) << text;
  return copy;
}

TEST(Security, TamperedPermissionsAreRefusedAtStartWithAClearError) {
  // The simulator's grant edited to let it publish thruster_command: the signature breaks.
  const std::string dir =
      edited_copy("security_tampered", "roles/simulator/permissions.p7s", [](std::string& t) {
        const std::string from = "<topic>helmsman/vessel_state</topic>";
        const auto at = t.find(from);
        ASSERT_NE(at, std::string::npos);
        t.insert(at, "<topic>helmsman/thruster_command</topic>");
      });
  const std::string log = temp_path("sim_tampered.txt");
  ChildProcess sim(secured_simulator(test_domain(0), dir, "sim_tampered.yaml"), log);
  EXPECT_EQ(sim.wait_for_exit(20s), 1);
  const std::string text = read_file(log);
  EXPECT_NE(text.find("roles/simulator/permissions.p7s: its signature does not verify"),
            std::string::npos)
      << text;
}

TEST(Security, MissingOrMismatchedCredentialsAreRefusedAtStart) {
  const std::string missing = edited_copy("security_missing", "governance.xml", [](auto&) {});
  std::filesystem::remove(missing + "/roles/simulator/key.pem");
  const std::string log = temp_path("sim_missing.txt");
  ChildProcess a(secured_simulator(test_domain(0), missing, "sim_missing.yaml"), log);
  EXPECT_EQ(a.wait_for_exit(20s), 1);
  EXPECT_NE(read_file(log).find("missing " + missing + "/roles/simulator/key.pem"),
            std::string::npos)
      << read_file(log);

  // Another role's key beside the simulator's certificate.
  const std::string swapped = edited_copy("security_swapped", "governance.xml", [](auto&) {});
  std::filesystem::copy_file(credentials() + "/roles/control/key.pem",
                             swapped + "/roles/simulator/key.pem",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string log2 = temp_path("sim_swapped.txt");
  ChildProcess b(secured_simulator(test_domain(0), swapped, "sim_swapped.yaml"), log2);
  EXPECT_EQ(b.wait_for_exit(20s), 1);
  EXPECT_NE(read_file(log2).find("is not the private key of"), std::string::npos)
      << read_file(log2);
}

TEST(Security, EnabledWithoutADirectoryIsAConfigurationError) {
  const std::string log = temp_path("sim_nodir.txt");
  const std::string config = write_file("sim_nodir.yaml", "camera: {enabled: false}\n");
  ChildProcess sim({HELMSMAN_SIMULATOR, "--domain", std::to_string(test_domain(0)), "--config",
                    config, "--set", "dds.security.enable=true"},
                   log);
  EXPECT_EQ(sim.wait_for_exit(20s), 2);
  EXPECT_NE(read_file(log).find("dds.security.dir"), std::string::npos) << read_file(log);
}

}  // namespace
}  // namespace helmsman::test
