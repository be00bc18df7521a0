#include <cstdio>
#include <memory>

#include "commands/command.h"
#include "core/errors.h"
#include "job/audio_jobs.h"

namespace fracaleido::cli {
namespace {

struct AudioOptions {
  std::string timeline;
  std::string output;
  std::string frames;
  CLI::Option* framesOption = nullptr;
  int width = 1200;
  SetOptions set;
};

struct BakeOptions {
  std::string timeline;
  std::string output;
  bool overwrite = false;
  SetOptions set;
};

}  // namespace

Command addAudioCommand(CLI::App& app) {
  auto options = std::make_shared<AudioOptions>();
  CLI::App* command =
      app.add_subcommand("audio", "Plot the audio's waveform and every drive's envelope against the frames");
  command->add_option("timeline", options->timeline, "Timeline YAML file")->required();
  command->add_option("-o,--output", options->output, "The plot: .png, .tif or .jpg")->required();
  options->framesOption =
      command->add_option("--frames", options->frames, "Plot from the first to the last of these frames");
  command->add_option("--width", options->width, "Width in pixels (default 1200)");
  addSetOption(*command, options->set);
  return {command, [options] {
            job::AudioPlotRequest request;
            request.timeline = options->timeline;
            request.overrides = options->set.overrides();
            request.output = options->output;
            if (options->framesOption->count() > 0) request.frames = options->frames;
            request.width = options->width;
            const job::AudioPlotResult result = job::plotAudioDrives(request);
            std::printf("%s: %d drive%s, frames %d-%d\n", options->output.c_str(), result.lanes,
                        result.lanes == 1 ? "" : "s", result.firstFrame, result.lastFrame);
            return 0;
          }};
}

Command addBakeAudioCommand(CLI::App& app) {
  auto options = std::make_shared<BakeOptions>();
  CLI::App* command = app.add_subcommand(
      "bake-audio", "Write the timeline with its audio drives as keys at every frame and the audio's SHA-256");
  command->add_option("timeline", options->timeline, "Timeline YAML file")->required();
  command->add_option("-o,--output", options->output, "The baked timeline (.yaml)")->required();
  command->add_flag("--overwrite", options->overwrite, "Replace the output if it exists");
  addSetOption(*command, options->set);
  return {command, [options] {
            job::BakeAudioRequest request;
            request.timeline = options->timeline;
            request.overrides = options->set.overrides();
            request.output = options->output;
            request.overwrite = options->overwrite;
            const job::BakeAudioResult result = job::bakeAudioFile(request);
            std::printf("%s: %d drive%s baked, %d keys each\n", options->output.c_str(), result.drives,
                        result.drives == 1 ? "" : "s", result.frames);
            return 0;
          }};
}

}  // namespace fracaleido::cli
