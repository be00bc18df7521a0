// libFuzzer target: any text as a --frames SPEC, against a few timeline lengths. It must give
// frames in increasing order within the timeline, or a UsageError naming --frames.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/errors.h"
#include "job/frame_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  for (int frameCount : {1, 48, 1'000'000}) {
    try {
      const std::vector<int> frames = fracaleido::job::parseFrameSpec(spec, frameCount);
      for (size_t i = 0; i < frames.size(); ++i) {
        if (frames[i] < 0 || frames[i] >= frameCount) std::abort();  // outside the timeline
        if (i > 0 && frames[i] <= frames[i - 1]) std::abort();       // not increasing, or twice
      }
    } catch (const fracaleido::UsageError& e) {
      if (std::string(e.what()).rfind("fracaleido: error: --frames: ", 0) != 0) std::abort();
    }
  }
  return 0;
}
