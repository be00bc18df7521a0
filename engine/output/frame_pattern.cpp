#include "output/frame_pattern.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <system_error>

#include "core/errors.h"

namespace fracaleido::output {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kForms = "#### or %04d";
// Temporary names are "<stem>.tmp-<suffix><extension>" (output::temporarySibling).
constexpr std::string_view kTemporaryMarker = ".tmp-";

struct FrameField {
  size_t begin = 0;
  size_t length = 0;
  int padding = 1;
};

bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// "%d" or "%0Nd" at text[at]: the field's length and padding.
std::optional<FrameField> printfFieldAt(const std::string& text, size_t at) {
  size_t i = at + 1;
  int padding = 1;
  if (i < text.size() && text[i] == '0') {
    size_t digitsEnd = i + 1;
    while (digitsEnd < text.size() && isDigit(text[digitsEnd])) ++digitsEnd;
    if (digitsEnd == i + 1 || digitsEnd - i > 3) return std::nullopt;  // %0d, or absurd widths
    padding = std::stoi(text.substr(i + 1, digitsEnd - i - 1));
    i = digitsEnd;
  }
  if (i >= text.size() || text[i] != 'd') return std::nullopt;
  return FrameField{at, i + 1 - at, std::max(padding, 1)};
}

std::vector<FrameField> frameFields(const std::string& name) {
  std::vector<FrameField> fields;
  for (size_t i = 0; i < name.size();) {
    if (name[i] == '#') {
      const size_t end = name.find_first_not_of('#', i);
      const size_t length = (end == std::string::npos ? name.size() : end) - i;
      fields.push_back({i, length, static_cast<int>(length)});
      i += length;
    } else if (name[i] == '%') {
      const std::optional<FrameField> field = printfFieldAt(name, i);
      if (field) fields.push_back(*field);
      i += field ? field->length : 1;
    } else {
      ++i;
    }
  }
  return fields;
}

// The names in folder, or none when it does not exist (yet).
std::vector<std::string> fileNamesIn(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code typeError;
    if (it->is_regular_file(typeError)) names.push_back(it->path().filename().string());
  }
  return names;
}

}  // namespace

FramePattern FramePattern::parse(const std::string& pattern) {
  const fs::path path(pattern);
  const std::string name = path.filename().string();
  const std::vector<FrameField> fields = frameFields(name);
  if (fields.empty()) {
    const bool inFolder = !frameFields(path.parent_path().string()).empty();
    throw UsageError("-o", inFolder ? "the frame number (" + std::string(kForms) +
                                          ") must be in the file name, not the folder: '" + pattern + "'"
                                    : "an image sequence needs a frame number in the file name (" +
                                          std::string(kForms) + "), got '" + pattern + "'");
  }
  if (fields.size() > 1)
    throw UsageError("-o", "expected one frame number field (" + std::string(kForms) + ") in the file name, got " +
                               std::to_string(fields.size()) + " in '" + pattern + "'");
  FramePattern result;
  result.text_ = pattern;
  result.folder_ = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  result.prefix_ = name.substr(0, fields[0].begin);
  result.suffix_ = name.substr(fields[0].begin + fields[0].length);
  result.padding_ = fields[0].padding;
  return result;
}

fs::path FramePattern::pathFor(int frame) const {
  std::string digits = std::to_string(frame);
  if (digits.size() < static_cast<size_t>(padding_))
    digits.insert(0, static_cast<size_t>(padding_) - digits.size(), '0');
  return folder_ / (prefix_ + digits + suffix_);
}

int FramePattern::frameOfName(const std::string& fileName) const {
  if (fileName.size() <= prefix_.size() + suffix_.size() || !fileName.starts_with(prefix_) ||
      !fileName.ends_with(suffix_))
    return -1;
  const std::string digits = fileName.substr(prefix_.size(), fileName.size() - prefix_.size() - suffix_.size());
  if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), isDigit)) return -1;
  const int frame = std::stoi(digits);
  // Only the spelling pathFor() writes: with #### "12" and "00012" are not frame 12.
  return pathFor(frame).filename().string() == fileName ? frame : -1;
}

std::vector<int> FramePattern::existingFrames() const {
  std::vector<int> frames;
  for (const std::string& name : fileNamesIn(folder_)) {
    const int frame = frameOfName(name);
    if (frame >= 0) frames.push_back(frame);
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

int FramePattern::frameOfTemporary(const std::string& name) const {
  // Cut ".tmp-<suffix>" out (it ends at the extension's dot, or the end) and ask whether what
  // remains is a frame of this pattern.
  for (size_t marker = name.find(kTemporaryMarker); marker != std::string::npos;
       marker = name.find(kTemporaryMarker, marker + 1)) {
    const size_t randomBegin = marker + kTemporaryMarker.size();
    const size_t randomEnd = std::min(name.find('.', randomBegin), name.size());
    if (randomEnd == randomBegin) continue;
    const int frame = frameOfName(name.substr(0, marker) + name.substr(randomEnd));
    if (frame >= 0) return frame;
  }
  return -1;
}

std::vector<fs::path> FramePattern::leftoverTemporaries() const {
  std::vector<fs::path> leftovers;
  for (const std::string& name : fileNamesIn(folder_))
    if (frameOfTemporary(name) >= 0) leftovers.push_back(folder_ / name);
  std::sort(leftovers.begin(), leftovers.end());
  return leftovers;
}

std::vector<fs::path> FramePattern::leftoverTemporaries(const std::vector<int>& frames) const {
  std::vector<fs::path> leftovers;
  for (const fs::path& path : leftoverTemporaries())
    if (std::find(frames.begin(), frames.end(), frameOfTemporary(path.filename().string())) != frames.end())
      leftovers.push_back(path);
  return leftovers;
}

}  // namespace fracaleido::output
