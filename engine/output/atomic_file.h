#pragma once
// Write-then-rename, so nothing half-written ever carries a final name (docs/output.md). The temporary file sits in the
// same folder as the final one (a rename across file systems is not atomic) and keeps its extension, so a writer that
// picks the format by extension still works and `--resume` can recognise leftovers:
//   out/f_0012.exr  ->  out/f_0012.tmp-k3x9q2.exr
#include <filesystem>
#include <string>
#include <string_view>

namespace fracaleido::output {

class AtomicFile {
 public:
  // Creates an empty, uniquely named temporary file beside finalPath (so a missing or
  // unwritable folder fails here, before any work). Throws Failure naming the path and the
  // system's reason.
  explicit AtomicFile(std::filesystem::path finalPath);
  // Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& finalPath() const { return finalPath_; }
  // Where to write the content. Valid until commit() or destruction.
  const std::filesystem::path& tempPath() const { return tempPath_; }

  // Flushes the temporary file to disk and renames it onto finalPath, atomically replacing
  // an existing file. Throws Failure on error (the temporary file is then still removed by the
  // destructor). Call at most once.
  void commit();

 private:
  void removeTemp() noexcept;

  std::filesystem::path finalPath_;
  std::filesystem::path tempPath_;  // empty once committed or moved from
};

// Refuses, before any work, an output folder that cannot take a new file: UsageError naming
// `flag` when it does not exist, is not a folder, or refuses a probe file (created and removed
// at once). Permission bits alone cannot tell: root ignores them, and read-only mounts or
// /proc refuse files whatever the bits say. An empty `folder` is the current one.
void checkOutputFolder(const std::filesystem::path& folder, const std::string& flag);

// Refuses, before any work, to replace `path` unless `overwrite`: UsageError("-o", "'PATH'
// already exists: give --overwrite to replace it"). A dangling symbolic link counts as there
// (the write would follow it); a path that cannot be looked at is left to the write to report.
void refuseToReplace(const std::filesystem::path& path, bool overwrite);

// Writes `text` to finalPath through an AtomicFile (a manifest, a config). Failure on I/O errors.
void writeTextFileAtomically(const std::filesystem::path& finalPath, std::string_view text);

// "f_0012.exr" -> "f_0012.tmp-<suffix>.exr" (exposed for tests and for --resume's cleanup).
std::filesystem::path temporarySibling(const std::filesystem::path& finalPath, const std::string& suffix);

}  // namespace fracaleido::output
