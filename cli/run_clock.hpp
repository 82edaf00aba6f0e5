#pragma once
// The wall time a run has cost over all its parts. A checkpoint carries the time of the runs
// before it (its root attribute `wall_time`), so the summary of a resumed run gives what the
// whole run cost, while its rates divide this part's steps by this part's time.
#include <chrono>
#include <filesystem>

namespace shapeflow::cli {

class RunClock {
 public:
  RunClock() : start_(std::chrono::steady_clock::now()) {}

  // --restart FILE: the runs before took FILE's `wall_time`, or nothing in a checkpoint from
  // before the attribute (the time then counts from the restart).
  void continue_from(const std::filesystem::path& checkpoint);

  double since_restart() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double before_restart() const { return before_; }
  double total() const { return before_ + since_restart(); }

 private:
  std::chrono::steady_clock::time_point start_;
  double before_ = 0;
};

}  // namespace shapeflow::cli
