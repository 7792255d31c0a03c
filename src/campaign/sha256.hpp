#pragma once
// SHA-256 (FIPS 180-4), implemented here so that task and noise keys are fully specified and do
// not depend on a library's version. Used for the campaign's keys, never for security.
#include <cstdint>
#include <string_view>

#include "pipeline/task_spec.hpp"

namespace ttlsim::campaign {

pipeline::Key sha256(std::string_view message);

}  // namespace ttlsim::campaign
