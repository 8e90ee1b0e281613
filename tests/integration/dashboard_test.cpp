// The web dashboard in a real browser during a run: the simulator (paper scenario, camera
// on), perception, guidance, control and helmsman-bridge on one domain; headless Chromium
// (Debian's `chromium`) loads http://127.0.0.1:PORT/ from the bridge and dumps the DOM, where
// the page writes what it shows (data attributes of #live). Two dumps: the own ship moved
// between them, and every running service is listed as active. With HELMSMAN_SCREENSHOT set,
// a screenshot of the page goes to that path (docs/dashboard.png is made this way).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "paper_simulator.hpp"
#include "process.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;

int test_port() { return 40000 + static_cast<int>(getpid() % 10000); }

// What the page wrote into #live's data attributes.
struct PageState {
  int updates = 0;
  std::optional<double> own_x, own_y;
  std::map<std::string, std::string> services;  // name -> lifecycle state
};

std::optional<std::string> attribute(const std::string& dom, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex(name + "=\"([^\"]*)\""))) return std::nullopt;
  return m[1].str();
}

PageState parse_page(const std::string& dom) {
  PageState s;
  if (const auto u = attribute(dom, "data-updates")) s.updates = std::atoi(u->c_str());
  if (const auto x = attribute(dom, "data-own-x")) s.own_x = std::atof(x->c_str());
  if (const auto y = attribute(dom, "data-own-y")) s.own_y = std::atof(y->c_str());
  if (const auto list = attribute(dom, "data-services")) {
    std::stringstream in(*list);
    for (std::string item; std::getline(in, item, ',');) {
      const auto colon = item.find(':');
      if (colon != std::string::npos) s.services[item.substr(0, colon)] = item.substr(colon + 1);
    }
  }
  return s;
}

std::string chromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (std::filesystem::exists(p)) return p;
  }
  return "";
}

// One headless Chromium run on the page: its DOM after the page's own polling has run for
// a few seconds of virtual time, or a screenshot with `extra` = --screenshot=FILE. Each run
// has a profile of its own (a second browser on a profile still locked by the first would
// hand the page over to it and print nothing). `why` says what went wrong, if anything.
std::string run_chromium(const std::string& url, const std::string& name,
                         std::vector<std::string> extra, std::string& why) {
  static int runs = 0;
  const std::string run = name + "_" + std::to_string(++runs);
  const std::string profile = temp_path(run + "_profile");
  std::vector<std::string> argv{chromium(),
                                "--headless",
                                "--no-sandbox",  // the tests may run as root
                                "--disable-gpu",
                                "--disable-dev-shm-usage",
                                "--no-first-run",
                                "--user-data-dir=" + profile,
                                "--window-size=1300,1000",
                                "--virtual-time-budget=4000"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  argv.push_back(url);
  const std::string out = temp_path(run + ".html");
  std::string dom;
  {
    support::ChildProcess browser(argv, support::SpawnOptions{"", out, temp_path(run + ".err")});
    const int code = browser.wait_for_exit(120s);
    dom = read_file(out);
    why = "chromium run " + run + ": exit " + std::to_string(code) + ", " +
          std::to_string(dom.size()) + " bytes of DOM";
  }
  std::error_code ec;
  std::filesystem::remove_all(profile, ec);
  return dom;
}

const std::set<std::string> kServices = {"simulator", "perception", "guidance", "control",
                                         "bridge"};

bool every_service_active(const PageState& s) {
  for (const auto& name : kServices) {
    const auto it = s.services.find(name);
    if (it == s.services.end() || it->second != "active") return false;
  }
  return true;
}

TEST(Dashboard, HeadlessChromiumSeesTheOwnShipMoveAndEveryServiceListed) {
  if (chromium().empty()) GTEST_SKIP() << "no chromium: ./helmsman setup installs it";
  const int domain = test_domain(0);
  const int port = test_port();
  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/";
  const std::string d = std::to_string(domain);
  const std::string sim_config =
      write_file("dashboard_sim.yaml",
                 "scenario: " + kPaperScenario + "\ncamera: {enabled: true, rate_hz: 5}\n");
  ChildProcess bridge({HELMSMAN_BRIDGE, "--domain", d, "--set", "port=" + std::to_string(port),
                       "--log-level", "warn"},
                      temp_path("dashboard_bridge.err"));
  ChildProcess perception({HELMSMAN_PERCEPTION, "--domain", d, "--log-level", "warn"});
  ChildProcess guidance({HELMSMAN_GUIDANCE, "--domain", d, "--log-level", "warn"});
  ChildProcess control({HELMSMAN_CONTROL, "--domain", d, "--log-level", "warn"});
  ChildProcess sim(
      {HELMSMAN_SIMULATOR, "--domain", d, "--config", sim_config, "--log-level", "warn"});

  PageState first;
  std::string why;
  ASSERT_TRUE(eventually(
      [&] {
        first = parse_page(run_chromium(url, "dashboard_first", {"--dump-dom"}, why));
        return first.updates > 0 && first.own_x && every_service_active(first);
      },
      240s))
      << "updates " << first.updates << ", services " << first.services.size() << "; " << why
      << "; bridge: " << read_file(temp_path("dashboard_bridge.err"));
  for (const auto& [name, state] : first.services) {
    EXPECT_TRUE(kServices.contains(name)) << "only the running services: " << name;
  }

  PageState second;
  double moved = 0.0;
  EXPECT_TRUE(eventually(  // the ship gets under way once guidance has a plan
      [&] {
        second = parse_page(run_chromium(url, "dashboard_second", {"--dump-dom"}, why));
        if (!second.own_x || !second.own_y) return false;
        moved = std::hypot(*second.own_x - *first.own_x, *second.own_y - *first.own_y);
        return moved > 0.05;
      },
      240s))
      << "the own ship moved " << moved << " m between the two dumps; " << why;
  EXPECT_TRUE(every_service_active(second));

  if (const char* shot = std::getenv("HELMSMAN_SCREENSHOT")) {
    run_chromium(url, "dashboard_shot", {std::string("--screenshot=") + shot}, why);
    EXPECT_TRUE(std::filesystem::exists(shot)) << shot << "; " << why;
  }
  EXPECT_FALSE(bridge.exited() || sim.exited() || guidance.exited() || control.exited() ||
               perception.exited());
}

}  // namespace
}  // namespace helmsman::test
