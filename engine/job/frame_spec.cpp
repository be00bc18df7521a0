#include "job/frame_spec.h"

#include <algorithm>
#include <charconv>
#include <string_view>

#include "core/errors.h"

namespace fracaleido::job {
namespace {

constexpr std::string_view kForms = "such as 12, 0-47, 0-239:10 or 1,5,10-20";

[[noreturn]] void failSpec(const std::string& message) { throw UsageError("--frames", message); }

int readFrameNumber(std::string_view text, std::string_view part) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value < 0)
    failSpec("expected a frame number (0 or more), got '" + std::string(text) + "' in '" + std::string(part) + "'");
  return value;
}

// One comma-separated part: N, A-B or A-B:STEP.
void addPart(std::string_view part, int frameCount, std::vector<int>& frames) {
  const size_t colon = part.find(':');
  const std::string_view range = part.substr(0, colon);
  int step = 1;
  if (colon != std::string_view::npos) {
    step = readFrameNumber(part.substr(colon + 1), part);
    if (step < 1) failSpec("a step must be at least 1, got 0 in '" + std::string(part) + "'");
  }
  const size_t dash = range.find('-');
  const int first = readFrameNumber(range.substr(0, dash), part);
  const int last = dash == std::string_view::npos ? first : readFrameNumber(range.substr(dash + 1), part);
  if (colon != std::string_view::npos && dash == std::string_view::npos)
    failSpec("a step needs a range (A-B:STEP), got '" + std::string(part) + "'");
  if (last < first)
    failSpec("the range '" + std::string(range) + "' runs backwards (write " + std::to_string(last) + "-" +
             std::to_string(first) + ")");
  if (last > frameCount - 1)
    failSpec("frame " + std::to_string(last) + " is past the last frame of the timeline (" +
             std::to_string(frameCount - 1) + ")");
  for (int f = first; f <= last; f += step) frames.push_back(f);
}

}  // namespace

std::vector<int> parseFrameSpec(const std::string& spec, int frameCount) {
  if (spec.empty()) failSpec("expected frames " + std::string(kForms) + ", got nothing");
  std::vector<int> frames;
  std::string_view rest = spec;
  while (true) {
    const size_t comma = rest.find(',');
    std::string_view part = rest.substr(0, comma);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);  // "1, 5" reads as "1,5"
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    if (part.empty()) failSpec("expected frames " + std::string(kForms) + ", got an empty part in '" + spec + "'");
    addPart(part, frameCount, frames);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

std::string describeFrames(const std::vector<int>& frames) {
  // Runs of a constant step of at least 3 frames become A-B or A-B:STEP.
  std::string out;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i + 1;
    const int step = j < frames.size() ? frames[j] - frames[i] : 1;
    while (j < frames.size() && frames[j] - frames[j - 1] == step) ++j;
    if (!out.empty()) out += ",";
    if (j - i >= 3) {
      out += std::to_string(frames[i]) + "-" + std::to_string(frames[j - 1]) +
             (step > 1 ? ":" + std::to_string(step) : "");
      i = j;
    } else {
      out += std::to_string(frames[i]);
      ++i;
    }
  }
  return out;
}

}  // namespace fracaleido::job
