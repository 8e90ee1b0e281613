#pragma once
// DDS Security documents derived from the topic contract (OMG DDS-Security 1.1, the builtin
// DDS:Access:Permissions plugin): the governance every participant shares and one
// permissions grant per contract role, allowing exactly the topics the contract lists the
// role on. Pure text generation; signing (S/MIME) is done by `./helmsman security init`.

#include <string>
#include <string_view>
#include <vector>

#include "helmsman/contract/contract.hpp"

namespace helmsman::contract {

// The DDS topic names (permission patterns) a role may publish and subscribe: its
// contract endpoints, once each, with {vessel_id} as the wildcard `*`.
struct Grants {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};
Grants grants_of(const Contract& c, std::string_view role);

// A topic name as a permissions pattern: {vessel_id} -> `*`.
std::string permission_pattern(std::string_view topic);

// The identity certificate's subject of a role, as openssl's -subj takes it
// ("/O=Helmsman/CN=helmsman-control") and as the permissions name it (RFC 2253 order,
// "CN=helmsman-control,O=Helmsman"). Throws std::invalid_argument for a role name that
// is not [a-z0-9_]+ (it becomes a file and a certificate name).
std::string identity_subject_openssl(std::string_view role);
std::string identity_subject(std::string_view role);

// Domain id range and validity of the documents (ISO 8601 UTC, "2026-12-22T00:00:00").
struct SecurityScope {
  int domain_min = 0;
  int domain_max = 232;
  std::string not_before;
  std::string not_after;
};

// Governance: unauthenticated participants refused, join access control, discovery and
// liveliness encrypted, every topic (`*`) with read and write access control, discovery
// and liveliness protection, submessages signed and payloads encrypted.
std::string governance_xml(const SecurityScope& scope);
// One grant for `role` (default DENY): publish and subscribe exactly grants_of(c, role).
// Throws std::invalid_argument when the role is not among the contract's services.
std::string permissions_xml(const Contract& c, std::string_view role, const SecurityScope& scope);

}  // namespace helmsman::contract
