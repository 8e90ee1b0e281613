// Contract test 3: a running service's endpoints, discovered through the DDS built-in topics
// by Cyclone DDS (helmsman-ddscheck endpoints), match the contract: topic names, type names
// and QoS, and every endpoint the contract lists for the service is there. The same check
// against a contract that differs must fail, after discovering the service (exit 1, not
// the "nothing discovered" exit 3).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "process.hpp"

namespace helmsman::test {
namespace {

constexpr int kNothingDiscovered = 3;

struct CheckResult {
  int exit_code = -1;
  nlohmann::json report;  // ddscheck's --json object (null if none)
};

struct CheckOptions {
  std::string contract_file;   // empty: the embedded contract
  bool allow_missing = false;  // --allow-missing
};

CheckResult check_endpoints(int domain, const std::string& service,
                            const CheckOptions& options = {}) {
  std::vector<std::string> args{HELMSMAN_DDSCHECK,      "endpoints", "--domain",
                                std::to_string(domain), "--service", service,
                                "--duration",           "3",         "--json"};
  if (!options.contract_file.empty()) {
    args.push_back("--file");
    args.push_back(options.contract_file);
  }
  if (options.allow_missing) args.push_back("--allow-missing");
  const auto out = std::filesystem::temp_directory_path() /
                   ("endpoints_" + std::to_string(getpid()) + "_" + service + ".json");
  CheckResult r;
  {
    support::ChildProcess check(args, {"", out.string(), ""});
    r.exit_code = check.wait_for_exit(std::chrono::seconds(20));
  }
  std::ifstream in(out);
  r.report = nlohmann::json::parse(in, nullptr, false);
  std::filesystem::remove(out);
  return r;
}

struct ServiceBinary {
  std::string service;  // contract name
  std::string path;
  std::vector<std::string> extra = {};  // service-specific flags
  // The contract's monitor role also covers observer processes (tests, pipebench) that
  // publish a mission and read every topic; the monitor service itself reads only the
  // heartbeats, so its missing endpoints are notes, not failures.
  bool allow_missing = false;
  friend void PrintTo(const ServiceBinary& s, std::ostream* os) { *os << s.service; }
};

class Endpoints : public ::testing::TestWithParam<ServiceBinary> {};

TEST_P(Endpoints, RunningServiceMatchesContract) {
  const int domain = test_domain(0);
  const auto& [name, path, extra, allow_missing] = GetParam();
  std::vector<std::string> args{
      path, "--domain", std::to_string(domain), "--run-for", "30", "--log-level", "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  ChildProcess service(args);
  ASSERT_TRUE(service.started());
  const auto own = check_endpoints(domain, name, {"", allow_missing});
  EXPECT_EQ(own.exit_code, 0) << own.report.dump();
  ASSERT_TRUE(own.report.is_object());
  EXPECT_GE(own.report["discovered"].get<int>(), 2);
  EXPECT_EQ(own.report["mismatches"].get<int>(), 0);
  if (!allow_missing) {
    EXPECT_TRUE(own.report["missing"].empty()) << own.report["missing"].dump();
  }

  const auto other = check_endpoints(domain, name == "guidance" ? "simulator" : "guidance");
  EXPECT_EQ(other.exit_code, 1) << "endpoints of another service's role went unnoticed";
  ASSERT_TRUE(other.report.is_object());
  EXPECT_GT(other.report["discovered"].get<int>(), 0);
  EXPECT_GT(other.report["mismatches"].get<int>() + int(other.report["missing"].size()), 0);
  EXPECT_EQ(service.stop(), 0);
}

// The contract file in data/ gives the monitor's status reader a different durability.
TEST(EndpointsNegative, DurabilityMismatchIsFound) {
  const int domain = test_domain(1);
  ChildProcess service({HELMSMAN_MONITOR, "--domain", std::to_string(domain), "--run-for", "30",
                        "--log-level", "warn"});
  ASSERT_TRUE(service.started());
  const auto r = check_endpoints(domain, "monitor",
                                 {HELMSMAN_TEST_DATA "/monitor_reader_volatile.yaml", true});
  EXPECT_EQ(r.exit_code, 1) << "a durability mismatch with the contract went unnoticed";
  ASSERT_TRUE(r.report.is_object());
  EXPECT_GE(r.report["discovered"].get<int>(), 2) << "the monitor was not discovered";
  EXPECT_EQ(r.report["mismatches"].get<int>(), 1);
  bool durability_named = false;
  for (const auto& e : r.report["endpoints"]) {
    for (const auto& p : e["problems"]) {
      durability_named = durability_named ||
                         (e["topic"] == "helmsman/service_status" && !e["writer"].get<bool>() &&
                          p.get<std::string>().starts_with("durability"));
    }
  }
  EXPECT_TRUE(durability_named) << r.report.dump();
  EXPECT_EQ(service.stop(), 0);
}

// Nobody in the domain: its own exit code, not a mismatch.
TEST(EndpointsNegative, NothingDiscoveredHasItsOwnExitCode) {
  const auto r = check_endpoints(220 + static_cast<int>(getpid() % 12), "monitor");
  EXPECT_EQ(r.exit_code, kNothingDiscovered);
  ASSERT_TRUE(r.report.is_object());
  EXPECT_EQ(r.report["discovered"].get<int>(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Services, Endpoints,
    ::testing::Values(
        ServiceBinary{"monitor", HELMSMAN_MONITOR, {}, true},
        ServiceBinary{"simulator", HELMSMAN_SIMULATOR},
        ServiceBinary{"guidance", HELMSMAN_GUIDANCE},
        ServiceBinary{"perception", HELMSMAN_PERCEPTION},
        ServiceBinary{"control", HELMSMAN_CONTROL},
        ServiceBinary{"evaluation", HELMSMAN_EVALUATION, {"--set", "run_dir=" HELMSMAN_RUN_DIR}},
        // With the ros2 backend every endpoint of the
        // role exists (rt/RAS_TN_DB/... included).
        ServiceBinary{"vessel_gateway", HELMSMAN_GATEWAY, {"--set", "backend=ros2"}},
        ServiceBinary{"recorder", HELMSMAN_RECORDER,
                      {"--set", "camera=true", "--set", "output=" HELMSMAN_RUN_DIR "/endpoints.mcap"}},
        ServiceBinary{"bridge", HELMSMAN_BRIDGE,
                      {"--set", "camera=true", "--set", "port=" HELMSMAN_BRIDGE_PORT}}),
    [](const auto& param_info) { return param_info.param.service; });

}  // namespace
}  // namespace helmsman::test
