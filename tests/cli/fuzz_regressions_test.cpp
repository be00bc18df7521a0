// Inputs the fuzzer once found (tests/fuzz/regressions): each must now end, quickly, in a
// clear bad-input error. Run here too so the regular suite guards them without a fuzz build.
#include <chrono>
#include <gtest/gtest.h>

#include "run_command.h"

namespace fracaleido::testing {

TEST(FuzzRegressions, EveryFoundInputIsABadInputErrorNotAHang) {
  const std::filesystem::path folder = std::string(FRACALEIDO_TEST_DATA) + "/fuzz/regressions";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const auto start = std::chrono::steady_clock::now();
    // `timeout` turns a hang into exit 124 instead of a stuck suite.
    const CommandResult result = runFracaleido("validate " + entry.path().string(), "timeout 20");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(result.exitCode, 2) << entry.path() << ": " << result.err;
    EXPECT_TRUE(result.err.starts_with(entry.path().string() + ":")) << result.err;
    EXPECT_LT(seconds, 5.0) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 2);
}

}  // namespace fracaleido::testing
