#include <cstdio>
#include <memory>

#include "commands/command.h"
#include "job/encode_job.h"

namespace fracaleido::cli {

Command addEncodeCommand(CLI::App& app) {
  auto request = std::make_shared<job::EncodeRequest>();
  CLI::App* command = app.add_subcommand("encode", "Turn an existing image sequence into a video");
  command->add_option("pattern", request->pattern, "The frames: 'frames/f_####.exr' or 'frames/f_%04d.png'")
      ->required();
  command->add_option("-o,--output", request->output, "The video: .mp4 (H.264), .mov (ProRes), .mkv (FFV1)")
      ->required();
  command->add_option("--fps", request->fps,
                      "Frames per second (default: the frames' own, which Fracaleido's images carry; else 30)");
  command->add_flag("--overwrite", request->overwrite, "Replace the video if it exists (else refused)");
  command->add_option("--codec", request->codec, "h264, prores_hq, prores_4444 or ffv1 (default: by container)");
  command->add_option("--crf", request->crf, "H.264 quality: 0 (lossless) .. 51, lower is better (default 18)");
  command->add_option("--preset", request->preset, "H.264 speed: ultrafast .. placebo (default medium)");
  command->add_option("--audio", request->audio,
                      "A soundtrack (any file FFmpeg decodes), cut or padded to the video's length: AAC in .mp4, "
                      "PCM in .mov and .mkv");
  command->add_option("--audio-offset", request->audioOffset,
                      "When the audio starts after frame 0, e.g. 1.5s; negative skips into it (default 0)");
  addColorOptions(*command, request->color);
  return {command, [request] {
            const job::EncodeResult result = job::encodeSequence(*request);
            std::printf("wrote %s (%d frames %d-%d, %dx%d, %s, %g fps) in %.2f s\n", request->output.c_str(),
                        result.frames, result.firstFrame, result.lastFrame, result.width, result.height,
                        result.codec.c_str(), result.fps, result.seconds);
            return 0;
          }};
}

}  // namespace fracaleido::cli
