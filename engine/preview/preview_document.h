#pragma once
// The timeline the preview shows: the file on disk as last read well, the page's overrides on
// top (as --set), and what went wrong with the last read, if anything. Every change bumps the
// generation the page polls for.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "timeline/timeline.h"

namespace fracaleido::preview {

// The file changed on disk since the page read it: nothing was written (the server says 409).
class Conflict : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PreviewDocument {
 public:
  // Reads the file; a bad one is an error to show (the page starts without a picture).
  explicit PreviewDocument(std::filesystem::path file);

  // Reads the file again (after a save): a good read replaces the timeline, a bad one keeps the
  // last good timeline and sets error().
  void reload();

  // Sets (or, with nullopt, removes) the override of `path`, as --set PATH=VALUE would. The
  // timeline is read again with it; when that fails the override is not kept and the message
  // (a located InputError or UsageError) is thrown.
  void setOverride(const std::string& path, const std::optional<std::string>& value);
  // Several at once (the camera's position and look_at as it is dragged): one read, one generation.
  void setOverrides(const std::vector<std::pair<std::string, std::optional<std::string>>>& values);
  void clearOverrides();

  // Writes the overrides into the file (timeline/text_edit.h: only their values' text changes),
  // atomically, then reads it again without them. Refused, with nothing written: a file changed
  // on disk since it was read (Conflict; it is read again), an edit the text cannot take
  // (InputError), or an edited text whose values differ from the preview's (Failure: a bug).
  void writeOverridesToFile();
  // Adds a key at `timeSeconds` to the track at `path` in the file (makeTrack: a constant
  // becomes a track), written as writeOverridesToFile writes; the override of `path` goes.
  void addKeyToFile(const std::string& path, double timeSeconds, const std::string& value, bool makeTrack);

  const timeline::Timeline* timeline() const { return timeline_ ? &*timeline_ : nullptr; }
  const std::string& error() const { return error_; }  // "" when the last read was good
  uint64_t generation() const { return generation_; }
  const std::vector<timeline::Override>& overrides() const { return overrides_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  // Checks that the file is still the text read last, writes `edited` in its place and reads it.
  void replaceFile(const std::string& edited, const std::vector<timeline::Override>& remaining);

  std::filesystem::path file_;
  std::string text_;  // the file's bytes as last read
  std::vector<timeline::Override> overrides_;
  std::optional<timeline::Timeline> timeline_;
  std::string error_;
  uint64_t generation_ = 0;
};

}  // namespace fracaleido::preview
