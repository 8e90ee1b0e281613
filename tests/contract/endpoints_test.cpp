// Contract test 3: a running service's endpoints, discovered through the DDS built-in topics
// by Cyclone DDS (helmsman-ddscheck endpoints), match the contract: topic names, type names
// and QoS. The same check against a contract that differs must fail.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "process.hpp"

namespace helmsman::test {
namespace {

int check_endpoints(int domain, const std::string& service, const std::string& contract_file) {
  std::vector<std::string> args{
      HELMSMAN_DDSCHECK, "endpoints",  "--domain", std::to_string(domain), "--service",
      service,           "--duration", "3",        "--min-endpoints",      "2"};
  if (!contract_file.empty()) {
    args.push_back("--file");
    args.push_back(contract_file);
  }
  ChildProcess check(args);
  return check.wait_for_exit(std::chrono::seconds(20));
}

struct ServiceBinary {
  std::string service;  // contract name
  std::string path;
  std::vector<std::string> extra = {};  // service-specific flags
  friend void PrintTo(const ServiceBinary& s, std::ostream* os) { *os << s.service; }
};

class Endpoints : public ::testing::TestWithParam<ServiceBinary> {};

TEST_P(Endpoints, RunningServiceMatchesContract) {
  const int domain = test_domain(0);
  const auto& [name, path, extra] = GetParam();
  std::vector<std::string> args{
      path, "--domain", std::to_string(domain), "--run-for", "30", "--log-level", "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  ChildProcess service(args);
  ASSERT_TRUE(service.started());
  EXPECT_EQ(check_endpoints(domain, name, ""), 0);
  EXPECT_EQ(check_endpoints(domain, name == "guidance" ? "simulator" : "guidance", ""), 1)
      << "endpoints of another service's role went unnoticed";
  EXPECT_EQ(service.stop(), 0);
}

// The contract file in data/ gives the monitor's status reader a different durability.
TEST(EndpointsNegative, DurabilityMismatchIsFound) {
  const int domain = test_domain(1);
  ChildProcess service({HELMSMAN_MONITOR, "--domain", std::to_string(domain), "--run-for", "30",
                        "--log-level", "warn"});
  ASSERT_TRUE(service.started());
  EXPECT_EQ(check_endpoints(domain, "monitor", HELMSMAN_TEST_DATA "/monitor_reader_volatile.yaml"),
            1)
      << "a durability mismatch with the contract went unnoticed";
  EXPECT_EQ(service.stop(), 0);
}

INSTANTIATE_TEST_SUITE_P(Services, Endpoints,
                         ::testing::Values(ServiceBinary{"monitor", HELMSMAN_MONITOR},
                                           ServiceBinary{"simulator", HELMSMAN_SIMULATOR},
                                           ServiceBinary{"guidance", HELMSMAN_GUIDANCE},
                                           ServiceBinary{"perception", HELMSMAN_PERCEPTION},
                                           ServiceBinary{"control", HELMSMAN_CONTROL},
                                           ServiceBinary{"evaluation",
                                                         HELMSMAN_EVALUATION,
                                                         {"--set", "run_dir=" HELMSMAN_RUN_DIR}}),
                         [](const auto& param_info) { return param_info.param.service; });

}  // namespace
}  // namespace helmsman::test
