#pragma once
// `fracaleido encode 'frames/f_####.exr' -o film.mp4`: an existing image sequence (a farm's
// output) into a video, frame by frame, never holding more than a few frames. EXR frames go
// through the same colour path as rendering (the OCIO display/view transform, Rec.1886 unless
// another display is asked for); PNG, TIFF and JPEG frames are already display-referred and are
// taken as they are. docs/cli.md, docs/output.md.
#include <filesystem>
#include <optional>
#include <string>

#include "job/color_setup.h"

namespace fracaleido::job {

struct EncodeRequest {
  std::string pattern;               // "frames/f_####.exr" or "frames/f_%04d.png"
  std::filesystem::path output;      // .mp4, .mov or .mkv
  std::optional<double> fps;         // --fps; nullopt: the first frame's fracaleido:fps, else 30 (a timeline's default)
  std::optional<std::string> codec;  // --codec: h264, prores_hq, prores_4444, ffv1
  std::optional<int> crf;            // --crf (H.264)
  std::optional<std::string> preset;  // --preset (H.264)
  ColorRequest color;                 // EXR frames only
  bool overwrite = false;             // --overwrite: replace an existing video (else refused, as render refuses it)
  // --audio: a soundtrack, cut or padded to the video's length. --audio-offset ("1.5s", "-2"):
  // the audio starts that long after time 0 (frame 0), as a timeline's `audio: {offset}`.
  std::optional<std::filesystem::path> audio;
  std::optional<std::string> audioOffset;
};

struct EncodeResult {
  int frames = 0;
  int firstFrame = 0;
  int lastFrame = 0;
  int width = 0;
  int height = 0;
  std::string codec;  // "h264", ...
  double fps = 0;
  double seconds = 0;
};

// Checks everything first (exit 2, nothing written): the pattern, that its frames exist without
// gaps and share one size, the video options, the colour names, the soundtrack (decoded whole);
// then encodes. Frame N plays at N / fps, so a sequence from frame 48 at 24 fps starts 2 s into
// the timeline, and its audio 2 s - offset into the song. A failure while
// encoding (exit 1) leaves nothing under the output's name.
EncodeResult encodeSequence(const EncodeRequest& request);

}  // namespace fracaleido::job
