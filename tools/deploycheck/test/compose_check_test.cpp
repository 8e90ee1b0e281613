#include "compose_check.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace dc = helmsman::deploycheck;

namespace {

// The options block of every service's --help (libs/node/src/options.cpp).
const char* kNodeHelp =
    "usage: helmsman-x [--config FILE] [--domain N] [--log-level LEVEL] [--run-for SECONDS]"
    " [--set KEY=VALUE ...]\n"
    "  --config FILE      YAML configuration (strict: unknown keys are errors)\n"
    "  --domain N         DDS domain id, overrides dds.domain (0..232)\n";

dc::Context context(dc::Env env = {}) {
  return {HELMSMAN_SOURCE_DIR,
          [](const std::string&) { return std::optional(dc::parse_help_flags(kNodeHelp)); },
          std::move(env)};
}

const dc::Env kSplitEnv = {{"HELMSMAN_VESSEL_HOST", "192.168.1.10"},
                           {"HELMSMAN_PLANNER_HOST", "192.168.1.20"}};

std::string read(const std::string& relative) {
  std::ifstream in(std::string(HELMSMAN_SOURCE_DIR) + "/" + relative);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_FALSE(s.str().empty()) << relative;
  return s.str();
}

// Replaces the first occurrence of `from` after `anchor` (so one service is changed).
std::string replace_after(std::string text, const std::string& anchor, const std::string& from,
                          const std::string& to) {
  const auto start = text.find(anchor);
  EXPECT_NE(start, std::string::npos) << anchor;
  const auto at = text.find(from, start);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// In one service's block (its "\n  name:" line), `from` replaced by `to`.
struct Edit {
  std::string block, from, to;
};

// The findings for deploy/compose.yaml after the edits.
std::vector<dc::Finding> findings_after(const std::vector<Edit>& edits) {
  std::string text = read("deploy/compose.yaml");
  for (const auto& e : edits) text = replace_after(text, e.block, e.from, e.to);
  return dc::check_compose(text, "f", context());
}

std::string all_messages(const std::vector<dc::Finding>& findings) {
  std::string out;
  for (const auto& f : findings) out += f.service + ": " + f.message + "\n";
  return out;
}

bool mentions(const std::vector<dc::Finding>& findings, const std::string& service,
              const std::string& part) {
  for (const auto& f : findings) {
    if (f.service == service && f.message.find(part) != std::string::npos) return true;
  }
  return false;
}

// A finding of `service` ("" = the file) that says `part`; on failure, every finding.
::testing::AssertionResult found(const std::vector<dc::Finding>& findings,
                                 const std::string& service, const std::string& part) {
  if (mentions(findings, service, part)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "no finding of '" << service << "' saying '" << part << "' in:\n"
         << all_messages(findings);
}

}  // namespace

TEST(Interpolate, DefaultsRequiredAndEscapes) {
  const dc::Env env = {{"SET", "x"}, {"EMPTY", ""}};
  EXPECT_EQ(dc::interpolate("${SET:-d}/${UNSET:-d}/${EMPTY:-d}/${EMPTY-d}", env), "x/d/d/");
  EXPECT_EQ(dc::interpolate("$SET-$$SET-${UNSET}", env), "x-$SET-");
  EXPECT_EQ(dc::interpolate("${UNSET:-${SET}}", env), "x");
  EXPECT_THROW(dc::interpolate("${UNSET:?address needed}", env), dc::InputError);
  EXPECT_THROW(dc::interpolate("${EMPTY:?address needed}", env), dc::InputError);
  EXPECT_THROW(dc::interpolate("${SET", env), dc::InputError);
}

TEST(HelpFlags, ValueFlagsAndSwitches) {
  const auto flags = dc::parse_help_flags(kNodeHelp);
  EXPECT_TRUE(flags.at("--config"));
  EXPECT_TRUE(flags.at("--set"));
  EXPECT_TRUE(flags.at("--run-for"));
  EXPECT_FALSE(flags.at("--help"));
  EXPECT_EQ(flags.count("--rate"), 0u);
}

TEST(ComposeFile, SingleHostStackPasses) {
  const auto findings = dc::check_compose(read("deploy/compose.yaml"), "compose.yaml", context());
  EXPECT_TRUE(findings.empty()) << all_messages(findings);
}

TEST(ComposeFile, SplitStackPassesWithBothAddresses) {
  const auto findings = dc::check_compose(read("deploy/compose.split.yaml"), "compose.split.yaml",
                                          context(kSplitEnv));
  EXPECT_TRUE(findings.empty()) << all_messages(findings);
}

TEST(ComposeFile, SplitStackNeedsTheMachineAddresses) {
  EXPECT_THROW(dc::check_compose(read("deploy/compose.split.yaml"), "split", context()),
               dc::InputError);
}

TEST(ComposeFile, DomainMismatchIsFound) {
  const auto findings = findings_after({{"\n  guidance:", "\"${HELMSMAN_DOMAIN:-0}\"", "\"7\""}});
  EXPECT_TRUE(found(findings, "", "different DDS domains"));
}

TEST(ComposeFile, PeerListMissingAServiceIsFound) {
  const auto findings =
      findings_after({{"\n  control:", "simulator,perception,guidance,", "simulator,perception,"}});
  EXPECT_TRUE(found(findings, "control", "do not reach guidance"));
  EXPECT_EQ(findings.size(), 1u) << all_messages(findings);
}

TEST(ComposeFile, SplitPlannerOutsideTheVesselPeersIsFound) {
  const auto text = replace_after(
      read("deploy/compose.split.yaml"),
      "\n  guidance:", "dds.interfaces=[${HELMSMAN_PLANNER_HOST:?planner computer address}]",
      "dds.interfaces=[192.168.1.99]");
  const auto findings = dc::check_compose(text, "f", context(kSplitEnv));
  EXPECT_TRUE(found(findings, "simulator", "do not reach guidance (at 192.168.1.99)"));
  EXPECT_TRUE(found(findings, "guidance", "do not reach guidance"));
}

TEST(ComposeFile, UnknownFlagMissingConfigAndUnknownExecutableAreFound) {
  const auto findings =
      findings_after({{"\n  perception:", "--config,", "--rate, \"5\", --config,"},
                      {"\n  guidance:", "config/guidance.yaml", "config/guidence.yaml"},
                      {"\n  monitor:", "[helmsman-monitor,", "[helmsman-radar,"}});
  EXPECT_TRUE(found(findings, "perception", "'--rate' is not a flag"));
  EXPECT_TRUE(found(findings, "guidance", "config/guidence.yaml' does not exist"));
  EXPECT_TRUE(found(findings, "monitor", "'helmsman-radar' is not a service"));
  EXPECT_TRUE(found(findings, "monitor", "does not hold 'helmsman-radar'"));
}

TEST(ComposeFile, BadSetKeysAndFilesAreFound) {
  const auto findings = findings_after(
      {{"\n  simulator:", "config/scenarios/paper.yaml", "config/scenarios/nowhere.yaml"},
       {"\n  control:", "controller=", "controler="},
       {"\n  monitor:", "dds.shared_memory=false", "dds.shm=false"}});
  EXPECT_TRUE(found(findings, "simulator", "nowhere.yaml' does not exist"));
  EXPECT_TRUE(found(findings, "control", "'controler' is not a key"));
  EXPECT_TRUE(found(findings, "monitor", "unknown DDS key"));
}

TEST(ComposeFile, SharedMemoryBetweenContainersIsFound) {
  const auto findings =
      findings_after({{"\n  perception:", "dds.shared_memory=false", "dds.shared_memory=true"}});
  EXPECT_TRUE(found(findings, "perception", "shared memory"));
}

TEST(ComposeFile, UnbuiltExecutableIsFound) {
  auto c = context();
  c.flags_of = [](const std::string&) { return std::optional<dc::Flags>(); };
  const auto findings = dc::check_compose(read("deploy/compose.yaml"), "f", c);
  EXPECT_TRUE(found(findings, "guidance", "is not built"));
}

TEST(ComposeFile, MalformedInputIsAnInputError) {
  EXPECT_THROW(dc::check_compose("services: [unclosed", "f", context()), dc::InputError);
  EXPECT_THROW(dc::check_compose("version: 3\n", "f", context()), dc::InputError);
  const auto findings = dc::check_compose(
      "services:\n  a: {image: x, command: \"helmsman-a --x\"}\n", "f", context());
  EXPECT_TRUE(found(findings, "a", "must be a list"));
}

TEST(Launches, SplitFileGivesEachServiceItsMachineAndIpc) {
  const auto launches = dc::service_launches(read("deploy/compose.split.yaml"), "split", kSplitEnv);
  ASSERT_EQ(launches.size(), 6u);
  const auto& g = launches.at("guidance");
  EXPECT_EQ(g.image, "localhost/helmsman-guidance:latest");
  EXPECT_EQ(g.network_mode, "host");
  EXPECT_EQ(g.ipc, "");
  EXPECT_EQ(g.command.back(), "dds.interfaces=[192.168.1.20]");
  const auto& p = launches.at("perception");
  EXPECT_EQ(p.ipc, "host");
  EXPECT_EQ(p.command.back(), "dds.interfaces=[192.168.1.10]");
  EXPECT_THROW(dc::service_launches(read("deploy/compose.split.yaml"), "split", {}),
               dc::InputError);
}
