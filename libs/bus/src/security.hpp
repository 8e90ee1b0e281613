#pragma once
// DDS Security properties of a participant and the Fast DDS errors behind a refused one.
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <functional>
#include <string>

#include "helmsman/bus/participant.hpp"

namespace helmsman::bus {

// Sets the builtin plugins and the role's credential files (security_files) on pq.
void add_security(const SecurityConfig& config, const std::string& role,
                  eprosima::fastdds::dds::DomainParticipantQos& pq);

// Why the builtin plugins would refuse these credentials, checked with OpenSSL as they
// check them (identity certificate against the identity CA, its key, the governance and
// permissions signatures, a grant for the certificate's subject); empty when all pass.
std::string security_problem(const SecurityFiles& files);

// Runs `create` and returns the errors Fast DDS logged meanwhile (joined by "; ").
std::string errors_logged_during(const std::function<void()>& create);

}  // namespace helmsman::bus
