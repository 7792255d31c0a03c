#pragma once
// Canonical text of a scenario: what the task and noise keys hash (docs/campaign-spec.md,
// "Keys"). One line per key, keys in byte order, `path=value\n`. Numbers in the shortest
// scientific form that reads back to the same double (std::to_chars, e.g. 86400 → "8.64e+04"),
// strings JSON-quoted, lists as [a,b], booleans true/false. Two scenarios have the same text iff
// they have the same keys and bit-identical values.
#include <string>

#include "pipeline/task_spec.hpp"

namespace ttlsim::campaign {

std::string format_number(double x);
std::string format_value(const pipeline::Value& v);
std::string canonical_text(const pipeline::Scenario& s);

}  // namespace ttlsim::campaign
