#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "test_dirs.hpp"

namespace {

// A test case that passed leaves nothing in the temporary folder; a failed one's files are kept
// for inspection (test_dirs.hpp).
struct RemovePassedTestDirs : Catch::TestEventListenerBase {
  using TestEventListenerBase::TestEventListenerBase;
  void testCaseEnded(const Catch::TestCaseStats& stats) override {
    if (stats.totals.assertions.failed == 0) chladni::test::remove_test_dir(stats.testInfo.name);
  }
};

}  // namespace

CATCH_REGISTER_LISTENER(RemovePassedTestDirs)
