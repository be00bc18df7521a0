#pragma once
// `fracaleido bake-audio`: the timeline with every audio drive replaced by an ordinary linear
// track with a key at every frame (the driven value there), and `audio.sha256` set to the
// file's hash, so a render farm needs neither the audio nor a decoder (docs/audio.md, "Baking").
// At the frames the baked timeline evaluates to exactly the driven one's values.
#include <filesystem>
#include <span>
#include <string>

#include "timeline/overrides.h"

namespace fracaleido::timeline {

struct BakedTimeline {
  std::string text;  // the YAML to write (comments are not kept: it is generated)
  int drives = 0;    // values baked
  int frames = 0;    // keys per value
};

// Reads `path` with `overrides` (InputError as parseTimeline), evaluates every driven value at
// every frame, and returns the baked text for writing at `output` (audio.file is made relative
// to its folder). InputError at the root when the timeline has no audio, or no drive.
BakedTimeline bakeAudio(const std::filesystem::path& path, std::span<const Override> overrides,
                        const std::filesystem::path& output);

}  // namespace fracaleido::timeline
