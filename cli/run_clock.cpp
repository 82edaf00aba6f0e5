#include "cli/run_clock.hpp"

#include "core/io/hdf5_file.hpp"

namespace shapeflow::cli {

void RunClock::continue_from(const std::filesystem::path& checkpoint) {
  before_ = read_hdf5_attribute_or(checkpoint, "wall_time", 0);
}

}  // namespace shapeflow::cli
