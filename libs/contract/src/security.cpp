#include "helmsman/contract/security.hpp"

#include <algorithm>
#include <stdexcept>

namespace helmsman::contract {
namespace {

void add_once(std::vector<std::string>& list, std::string name) {
  if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(std::move(name));
}

void check_role(std::string_view role) {
  const bool ok = !role.empty() && std::all_of(role.begin(), role.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
  if (!ok) {
    throw std::invalid_argument("role '" + std::string(role) + "' is not [a-z0-9_]+");
  }
}

std::string domains_xml(const SecurityScope& s, const std::string& indent) {
  return indent + "<domains><id_range><min>" + std::to_string(s.domain_min) + "</min><max>" +
         std::to_string(s.domain_max) + "</max></id_range></domains>\n";
}

// <publish> or <subscribe> with its topics; nothing when the role has none on that side
// (an empty <topics> is not valid in the permissions schema).
std::string side_xml(const char* tag, const std::vector<std::string>& topics) {
  if (topics.empty()) return "";
  std::string out = std::string("        <") + tag + ">\n          <topics>\n";
  for (const auto& t : topics) out += "            <topic>" + t + "</topic>\n";
  return out + "          </topics>\n        </" + tag + ">\n";
}

constexpr const char* kXmlHead = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
constexpr const char* kSchema =
    "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
    "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/";

}  // namespace

std::string permission_pattern(std::string_view topic) { return resolve_name(topic, "*"); }

Grants grants_of(const Contract& c, std::string_view role) {
  Grants g;
  for (const Topic* t : c.published_by(role)) add_once(g.publish, permission_pattern(t->name));
  for (const Topic* t : c.subscribed_by(role)) add_once(g.subscribe, permission_pattern(t->name));
  return g;
}

std::string identity_subject_openssl(std::string_view role) {
  check_role(role);
  return "/O=Helmsman/CN=helmsman-" + std::string(role);
}

std::string identity_subject(std::string_view role) {
  check_role(role);
  return "CN=helmsman-" + std::string(role) + ",O=Helmsman";
}

std::string governance_xml(const SecurityScope& scope) {
  return std::string(kXmlHead) + "<dds " + kSchema + "omg_shared_ca_governance.xsd\">\n" +
         "  <domain_access_rules>\n    <domain_rule>\n" + domains_xml(scope, "      ") +
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
         "      <topic_access_rules>\n        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>SIGN</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n      </topic_access_rules>\n"
         "    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
}

std::string permissions_xml(const Contract& c, std::string_view role, const SecurityScope& scope) {
  if (std::find(c.services.begin(), c.services.end(), role) == c.services.end()) {
    throw std::invalid_argument("role '" + std::string(role) +
                                "' is not a service of the contract");
  }
  const Grants g = grants_of(c, role);
  return std::string(kXmlHead) + "<dds " + kSchema + "omg_shared_ca_permissions.xsd\">\n" +
         "  <permissions>\n    <grant name=\"helmsman-" + std::string(role) + "\">\n" +
         "      <subject_name>" + identity_subject(role) + "</subject_name>\n" +
         "      <validity><not_before>" + scope.not_before + "</not_before><not_after>" +
         scope.not_after + "</not_after></validity>\n" + "      <allow_rule>\n" +
         domains_xml(scope, "        ") + side_xml("publish", g.publish) +
         side_xml("subscribe", g.subscribe) + "      </allow_rule>\n" +
         "      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
}

}  // namespace helmsman::contract
