#pragma once
#include "helmsman/contract/contract.hpp"

namespace helmsman::ddscheck {

bool stop_requested();
int run_echo(const contract::Contract& c, int from_domain, int to_domain, double duration_s,
             bool json);
int run_endpoints(const contract::Contract& c, int domain, const std::string& service,
                  double duration_s, int min_endpoints, bool json);

}  // namespace helmsman::ddscheck
