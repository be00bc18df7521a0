#include "core/errors.h"

#include <gtest/gtest.h>

namespace fracaleido {

TEST(Errors, InputErrorNamesFileLineColumnAndKey) {
  const InputError error(FileLoc{"shots/a.yaml", 12, 7}, "camera.fov",
                         "must be between 0 and 180 (exclusive), got 190");
  EXPECT_STREQ(error.what(), "shots/a.yaml:12:7: error: camera.fov: must be between 0 and 180 (exclusive), got 190");
  EXPECT_EQ(error.loc().line, 12);
  EXPECT_EQ(error.key(), "camera.fov");
}

TEST(Errors, InputErrorWithoutPositionNamesOnlyTheFile) {
  const InputError error(FileLoc{"missing.yaml"}, "", "cannot read file");
  EXPECT_STREQ(error.what(), "missing.yaml: error: cannot read file");
}

TEST(Errors, UsageErrorNamesTheFlag) {
  const UsageError error("--frames", "expected N, A-B or A-B:STEP, got 'x'");
  EXPECT_STREQ(error.what(), "fracaleido: error: --frames: expected N, A-B or A-B:STEP, got 'x'");
}

}  // namespace fracaleido
