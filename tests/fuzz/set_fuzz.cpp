// libFuzzer target: --set arguments applied to a shipped timeline. The input's first line names
// the timeline (a file in timelines/; anything else: the first of them), each further line is
// one --set argument. Every input must end in a Timeline, an InputError, or a UsageError naming
// --set; anything else (a crash, another exception, a sanitizer report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "timeline/overrides.h"
#include "timeline/timeline.h"

namespace {

namespace timeline = fracaleido::timeline;

// The shipped timelines by file name, read once.
const std::map<std::string, std::string>& shippedTimelines() {
  static const std::map<std::string, std::string> timelines = [] {
    std::map<std::string, std::string> byName;
    for (const auto& entry : std::filesystem::directory_iterator(FRACALEIDO_TIMELINES_DIR)) {
      if (entry.path().extension() != ".yaml") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      byName[entry.path().filename().string()] = text.str();
    }
    if (byName.empty()) std::abort();  // built against the wrong folder
    return byName;
  }();
  return timelines;
}

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> lines;
  std::istringstream stream(input);
  for (std::string line; std::getline(stream, line) && lines.size() < 16;) lines.push_back(line);
  if (lines.empty()) return 0;

  const auto& timelines = shippedTimelines();
  const auto named = timelines.find(lines.front());
  const auto& [name, yaml] = named != timelines.end() ? *named : *timelines.begin();

  std::vector<timeline::Override> overrides;
  try {
    for (size_t i = 1; i < lines.size(); ++i) overrides.push_back(timeline::parseOverride(lines[i]));
    const timeline::Timeline t = timeline::parseTimeline(yaml, name, overrides);
    // As timeline_fuzz: all frames of a short timeline, the first of a long one.
    const int frames = timeline::frameCount(t);
    if (frames <= 64) timeline::validateTimeline(t);
    (void)timeline::evaluatedJson(t, 0.0);
    if (frames <= 4)
      for (const timeline::Warning& warning : timeline::cameraPathWarnings(t)) (void)warning.text();
  } catch (const fracaleido::InputError& e) {
    // Located in the file or at a flag, never anywhere else.
    if (!startsWith(e.what(), name + ":") && !startsWith(e.what(), "fracaleido: error: --set ")) std::abort();
  } catch (const fracaleido::UsageError& e) {
    if (!startsWith(e.what(), "fracaleido: error: --set")) std::abort();
  }
  return 0;
}
