#pragma once
// SHA-256 (FIPS 180-4) from OpenSSL's libcrypto: a standard digest, so task and noise keys are
// fully specified by the message alone. Used for the campaign's keys, never for security.
#include <string_view>

#include "pipeline/task_spec.hpp"

namespace ttlsim::campaign {

pipeline::Key sha256(std::string_view message);

}  // namespace ttlsim::campaign
