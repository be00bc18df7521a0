// Inputs the fuzzer once found (tests/fuzz/regressions): each must now end, quickly, in a
// clear bad-input error. Run here too so the regular suite guards them without a fuzz build.
#include <gtest/gtest.h>
#include <chrono>

#include "run_command.h"

namespace fracaleido::testing {

TEST(FuzzRegressions, EveryFoundInputIsABadInputErrorNotAHang) {
  const std::filesystem::path folder = std::string(FRACALEIDO_TEST_DATA) + "/fuzz/regressions";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    // `timeout` turns a hang into exit 124 (and a failure here) instead of a stuck suite; how
    // slow an input may be is the fuzz phase's -timeout, not a clock in this test, which runs
    // under sanitizers and on loaded machines too.
    const CommandResult result = runFracaleido("validate " + entry.path().string(), "timeout 60");
    EXPECT_EQ(result.exitCode, 2) << entry.path() << ": " << result.err;
    EXPECT_TRUE(result.err.starts_with(entry.path().string() + ":")) << result.err;
    ++count;
  }
  EXPECT_GE(count, 2);
}

}  // namespace fracaleido::testing
