// The sweep's locks (cli/sweep/sweep_locks.cpp): one sweep per group of points, and on a file
// system without locks a warning instead of a refusal. The second case cannot be made on this
// machine's file systems, which all lock: the test program is linked with -Wl,--wrap=flock, and
// its flock fails with the errno a test asks for.
#include "cli/sweep/sweep_locks.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <iterator>
#include <string>

#include "core/error.hpp"

namespace {

int flock_fails_with = 0;

}  // namespace

extern "C" int __real_flock(int fd, int operation);
extern "C" int __wrap_flock(int fd, int operation) {
  if (flock_fails_with == 0) return __real_flock(fd, operation);
  errno = flock_fails_with;
  return -1;
}

namespace shapeflow::cli::sweep {
namespace {

namespace fs = std::filesystem;

std::ptrdiff_t open_descriptors() {
  return std::distance(fs::directory_iterator("/proc/self/fd"), fs::directory_iterator{});
}

class SweepLocksTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("shapeflow_sweep_locks_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    flock_fails_with = 0;
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(SweepLocksTest, ASecondSweepOfAHeldGroupIsRefusedNamingTheLock) {
  const SweepLocks first(dir_, {0, 1}, true);
  EXPECT_TRUE(first.held());
  // An array task of group 1 while the whole-campaign sweep runs.
  try {
    const SweepLocks second(dir_, {1}, false);
    FAIL() << "the second sweep took a lock the first holds";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".sweep.group1.lock"), std::string::npos) << e.what();
  }
  // Another group's task is free to run.
  const SweepLocks other(dir_, {2}, false);
  EXPECT_TRUE(other.held());
}

TEST_F(SweepLocksTest, LocksAreReleasedWithTheSweep) {
  const auto before = open_descriptors();
  { const SweepLocks first(dir_, {0, 1}, true); }
  EXPECT_EQ(open_descriptors(), before);
  const SweepLocks again(dir_, {0, 1}, true);
  EXPECT_TRUE(again.held());
}

TEST_F(SweepLocksTest, AFileSystemWithoutLocksWarnsAndHoldsNone) {
  const auto before = open_descriptors();
  // Lustre mounted without flock answers ENOSYS; NFS without a lock daemon ENOLCK.
  for (const int error : {ENOSYS, ENOLCK, EOPNOTSUPP}) {
    flock_fails_with = error;
    const SweepLocks locks(dir_, {0, 1}, true);
    EXPECT_FALSE(locks.held()) << "errno " << error;
    EXPECT_EQ(open_descriptors(), before) << "errno " << error;
  }
}

TEST_F(SweepLocksTest, AHeldLockIsStillRefusedWhereTheFileSystemLocks) {
  // EWOULDBLOCK is the answer of a file system that locks: another sweep, not a missing feature.
  flock_fails_with = EWOULDBLOCK;
  EXPECT_THROW(SweepLocks(dir_, {0}, false), InputError);
}

TEST_F(SweepLocksTest, AnUnopenableLockFileIsAnErrorNamingIt) {
  const fs::path missing = dir_ / "no-such-folder";
  try {
    const SweepLocks locks(missing, {0}, true);
    FAIL() << "a lock in a missing folder was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((missing / ".sweep.lock").string()), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace shapeflow::cli::sweep
