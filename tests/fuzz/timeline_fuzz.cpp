// libFuzzer target: any bytes through the timeline loader and validator. Every input must end
// in a Timeline or an InputError; anything else (a crash, another exception, a sanitizer
// report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.h"
#include "timeline/timeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const fracaleido::timeline::Timeline timeline = fracaleido::timeline::parseTimeline(text, "fuzz.yaml");
    // Evaluating every frame of a 1,000,000-frame timeline is legal but slow; the fuzzer
    // looks for crashes, so a few frames are enough.
    if (fracaleido::timeline::frameCount(timeline) <= 64)
      fracaleido::timeline::validateTimeline(timeline);
    else
      (void)fracaleido::timeline::evaluate(timeline, 0.0);
  } catch (const fracaleido::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
