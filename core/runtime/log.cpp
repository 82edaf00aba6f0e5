#include "core/runtime/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <string>

namespace shapeflow {

void configure_logging(int rank, int size, spdlog::level::level_enum level) {
  auto logger = spdlog::stderr_color_mt("shapeflow");
  const std::string tag = size > 1 ? "[rank " + std::to_string(rank) + "] " : "";
  logger->set_pattern("[%H:%M:%S] " + tag + "%^%l%$: %v");
  logger->set_level(rank == 0 ? level : spdlog::level::warn);
  spdlog::set_default_logger(logger);
}

}  // namespace shapeflow
