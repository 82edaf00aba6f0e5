#pragma once
#include <string>

namespace shapeflow {

// `git describe` of the tree this binary was built from, recorded in every output.
std::string code_version();

// The current UTC time, ISO 8601, for provenance.
std::string utc_timestamp();

}  // namespace shapeflow
