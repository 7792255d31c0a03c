#pragma once
// The files and folders a campaign writes beside its results file (docs/campaign-spec.md,
// "Checks before anything runs"), checked before any work: RESULTS, RESULTS.tmp, .journal, .lock (files) and
// RESULTS.bulk/, RESULTS.logs/ (folders).
#include <string>

namespace ttlsim::campaign {

// InputError naming the path when out is empty or a directory, its folder is missing or not
// writable, or one of its siblings exists as the wrong kind (a directory where a file goes) or
// cannot be written. Nothing is created.
void check_output_paths(const std::string& out);

}  // namespace ttlsim::campaign
