#pragma once
// Rank-aware logging on spdlog: rank 0 speaks at the chosen level, other ranks only warn and above,
// each line tagged with its rank when the run has several.
#include <spdlog/spdlog.h>

namespace shapeflow {

void configure_logging(int rank, int size, spdlog::level::level_enum level = spdlog::level::info);

}  // namespace shapeflow
