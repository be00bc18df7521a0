#pragma once
// The name of an image sequence: one file per frame, the frame number written into the file
// name (docs/cli.md):
//   out/f_####.exr  ->  out/f_0000.exr, out/f_0001.exr, ...   (padding = the number of #)
//   out/f_%04d.exr  ->  the same, printf style (%d: no padding)
// The frame field is part of the file name, never of the folder. Frame numbers wider than the
// padding simply take more digits (f_12345.exr), as printf does.
#include <filesystem>
#include <string>
#include <vector>

namespace fracaleido::output {

class FramePattern {
 public:
  // UsageError("-o", "...") when the file name has no frame field or more than one.
  static FramePattern parse(const std::string& pattern);

  // The file of `frame` (>= 0), zero-padded: pathFor(12) of "out/f_####.exr" is out/f_0012.exr.
  std::filesystem::path pathFor(int frame) const;

  // Frames whose final file exists in folder(), sorted. Only names pathFor() would produce
  // count (f_12.exr is not frame 12 of f_####.exr); temporaries never count. A missing
  // folder holds no frames.
  std::vector<int> existingFrames() const;

  // Files of this pattern that a writer left behind under a temporary name
  // (output::temporarySibling: "f_0012.tmp-k3x9q2.exr"), sorted. --resume removes them.
  std::vector<std::filesystem::path> leftoverTemporaries() const;
  // Only those of `frames`: what a job rendering these frames may remove while other jobs
  // (farm nodes sharing the folder) write theirs.
  std::vector<std::filesystem::path> leftoverTemporaries(const std::vector<int>& frames) const;

  // Where the frames go: the pattern's folder, or "." for a bare file name.
  const std::filesystem::path& folder() const { return folder_; }
  // The pattern as given to parse().
  const std::string& text() const { return text_; }

 private:
  FramePattern() = default;
  // The frame number in a final file name of this pattern, or -1.
  int frameOfName(const std::string& fileName) const;
  // The frame number of a temporary name of this pattern, or -1.
  int frameOfTemporary(const std::string& fileName) const;

  std::string text_;
  std::filesystem::path folder_;
  std::string prefix_;  // the file name before the frame field
  std::string suffix_;  // and after it
  int padding_ = 1;     // digits at least
};

}  // namespace fracaleido::output
