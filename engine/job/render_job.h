#pragma once
// `fracaleido render T.yaml -o 'out/f_####.exr'`: every frame of a timeline (or those --frames
// names) into an image sequence. Everything that can be refused is refused first (exit 2,
// nothing written): the timeline and every one of its frames, the pattern and its format, the
// frame spec, frames already in the folder (unless --resume or --overwrite), the colour names.
// Then one renderer renders every frame (shaders compiled once) while a writer thread writes
// the previous one.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "job/still_job.h"

namespace fracaleido::job {

// What to do with frames of the pattern that are already in the folder.
enum class ExistingFrames {
  Refuse,     // exit 2: the user says which of the two below
  Resume,     // render only the missing frames
  Overwrite,  // render every frame asked for, replacing files atomically
};

// --chunk-index I --chunk-size K: frames I*K .. I*K+K-1, the last chunk clamped to the
// timeline, so a Slurm array passes $SLURM_ARRAY_TASK_ID straight in.
struct FrameChunk {
  int index = 0;
  int size = 1;
};

// For a video output (-o film.mp4 / .mov / .mkv); nullopt = the container's default.
struct VideoRequest {
  std::optional<std::string> codec;   // --codec: h264, prores_hq, prores_4444, ffv1
  std::optional<int> crf;             // --crf (H.264)
  std::optional<std::string> preset;  // --preset (H.264)
};

struct RenderRequest {
  std::filesystem::path timeline;
  std::vector<timeline::Override> overrides;  // --set, in order
  // "out/f_####.exr" or "out/f_%04d.png" (output::FramePattern): an image sequence; or a video
  // file (.mp4, .mov, .mkv), encoded as the frames are rendered.
  std::string output;
  // At most one way of choosing frames; every frame when none is given.
  std::optional<std::string> frames;  // --frames SPEC (job/frame_spec.h)
  std::optional<FrameChunk> chunk;    // --chunk-index / --chunk-size
  std::optional<int> start, end;      // --start A --end B (end clamped to the timeline, with a warning)
  VideoRequest video;
  ExistingFrames existing = ExistingFrames::Refuse;
  std::optional<glm::ivec2> resolution;  // --resolution overrides output.resolution
  DeviceChoice device;
  ColorRequest color;
  int displayBits = 0;
  // Write each frame before rendering the next instead of alongside it: measures what the
  // overlap saves (tools/bench/overlap); FRACALEIDO_WRITE_INLINE=1 in the environment.
  bool writeInline = false;
};

// After all checks, before the device starts.
struct RenderPlan {
  std::vector<int> frames;  // to render, in order
  int skipped = 0;          // already there (--resume)
  int removedTemporaries = 0;
  glm::ivec2 resolution{0, 0};
};

struct FrameProgress {
  int frame = 0;              // the frame just written
  int done = 0;               // frames written so far, this one included
  int total = 0;              // frames this job writes
  double frameSeconds = 0;    // since the previous frame was written (the first: since rendering began)
  double elapsedSeconds = 0;  // since rendering began (device start and shader compile included)
  double renderSeconds = 0;   // what this frame cost the device to render (FrameInfo::renderSeconds)
};

struct RenderCallbacks {
  std::function<void(const std::string& warning)> warning;  // path safety, before anything renders
  std::function<void(const RenderPlan& plan)> started;
  std::function<void(const FrameProgress& progress)> frameDone;  // on the writer thread, in frame order
};

struct RenderResult {
  RenderPlan plan;
  int written = 0;
  double renderSeconds = 0;  // the renderer's work, all frames
  double writeSeconds = 0;   // the writer thread's work, all frames (overlapping the rendering)
  // CPU time of the output side (colour, encoding, IO): the writer's thread and those its
  // libraries start (x264's, OpenEXR's), not the renderer's or the Vulkan driver's.
  double outputCpuSeconds = 0;
  double framesSeconds = 0;  // from the first frame's render to the last frame stored
  double stallSeconds = 0;   // rendering waited for the writer (its queue was full)
  double tailSeconds = 0;    // after the last render, until every frame was stored
  double totalSeconds = 0;   // the whole job, device start included
  int validationErrors = 0;  // reported by the Vulkan validation layer, when it was on
  // SIGTERM or SIGINT arrived: the job stopped after the frame in flight (image sequences keep
  // every frame rendered so far; a video is abandoned, leaving nothing). The caller should
  // then die by that signal (job/stop_signals.h).
  int stoppedBySignal = 0;
};

RenderResult renderSequence(const RenderRequest& request, const RenderCallbacks& callbacks = {});

}  // namespace fracaleido::job
