#include "helmsman/contract/security.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace hc = helmsman::contract;

namespace {

bool has(const std::vector<std::string>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

// The <topic> entries between <tag> and </tag> of a permissions document.
std::set<std::string> topics_in(const std::string& xml, const std::string& tag) {
  std::set<std::string> out;
  const auto begin = xml.find("<" + tag + ">"), end = xml.find("</" + tag + ">");
  if (begin == std::string::npos) return out;
  for (auto at = xml.find("<topic>", begin); at != std::string::npos && at < end;
       at = xml.find("<topic>", at + 1)) {
    const auto close = xml.find("</topic>", at);
    out.insert(xml.substr(at + 7, close - at - 7));
  }
  return out;
}

TEST(ContractSecurity, OnlyControlMayPublishThrusterCommand) {
  const auto& c = hc::embedded();
  for (const auto& role : c.services) {
    EXPECT_EQ(has(hc::grants_of(c, role).publish, "helmsman/thruster_command"), role == "control")
        << role;
  }
  EXPECT_TRUE(has(hc::grants_of(c, "simulator").subscribe, "helmsman/thruster_command"));
}

TEST(ContractSecurity, EachGrantIsExactlyTheRolesContractTopics) {
  const auto& c = hc::embedded();
  const hc::SecurityScope scope{0, 232, "2026-12-01T00:00:00", "2027-12-01T00:00:00"};
  for (const auto& role : c.services) {
    const std::string xml = hc::permissions_xml(c, role, scope);
    std::set<std::string> published, subscribed;
    for (const auto* t : c.published_by(role)) published.insert(hc::permission_pattern(t->name));
    for (const auto* t : c.subscribed_by(role)) subscribed.insert(hc::permission_pattern(t->name));
    EXPECT_EQ(topics_in(xml, "publish"), published) << role;
    EXPECT_EQ(topics_in(xml, "subscribe"), subscribed) << role;
    EXPECT_NE(xml.find("<subject_name>" + hc::identity_subject(role) + "</subject_name>"),
              std::string::npos);
    EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
    EXPECT_NE(xml.find("<not_after>2027-12-01T00:00:00</not_after>"), std::string::npos);
  }
  // The supervisor only listens to heartbeats: no <publish> element at all.
  EXPECT_EQ(hc::permissions_xml(c, "supervisor", scope).find("<publish>"), std::string::npos);
  EXPECT_THROW(hc::permissions_xml(c, "intruder", scope), std::invalid_argument);
}

TEST(ContractSecurity, VesselIdTopicsBecomeWildcardsAndSubjectsMatchOpenssl) {
  EXPECT_EQ(hc::permission_pattern("rt/{vessel_id}/reference/actuation"),
            "rt/*/reference/actuation");
  EXPECT_TRUE(
      has(hc::grants_of(hc::embedded(), "vessel_gateway").publish, "rt/*/reference/actuation"));
  EXPECT_EQ(hc::identity_subject_openssl("control"), "/O=Helmsman/CN=helmsman-control");
  EXPECT_EQ(hc::identity_subject("control"), "CN=helmsman-control,O=Helmsman");
  EXPECT_THROW(hc::identity_subject("../etc"), std::invalid_argument);
}

TEST(ContractSecurity, GovernanceProtectsEveryTopicAndRefusesTheUnauthenticated) {
  const std::string g = hc::governance_xml({0, 232, "", ""});
  for (const char* rule :
       {"<allow_unauthenticated_participants>false</allow_unauthenticated_participants>",
        "<enable_join_access_control>true</enable_join_access_control>",
        "<discovery_protection_kind>ENCRYPT</discovery_protection_kind>",
        "<topic_expression>*</topic_expression>",
        "<enable_discovery_protection>true</enable_discovery_protection>",
        "<enable_read_access_control>true</enable_read_access_control>",
        "<enable_write_access_control>true</enable_write_access_control>",
        "<data_protection_kind>ENCRYPT</data_protection_kind>"}) {
    EXPECT_NE(g.find(rule), std::string::npos) << rule;
  }
}

}  // namespace
