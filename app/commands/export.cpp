#include <cstdio>
#include <memory>

#include "commands/command.h"
#include "job/export_camera_job.h"

namespace fracaleido::cli {
namespace {

struct CameraOptions {
  job::CameraExportRequest request;
  std::string frames;
  CLI::Option* framesOption = nullptr;
  SetOptions set;
};

int runExportCamera(CameraOptions& options) {
  job::CameraExportRequest& request = options.request;
  request.overrides = options.set.overrides();
  if (options.framesOption->count() > 0) request.frames = options.frames;
  const job::CameraExportResult result = job::exportCamera(request);
  for (const std::string& warning : result.warnings) std::fprintf(stderr, "%s\n", warning.c_str());
  std::printf("wrote %s (camera, %d frame%s)\n", request.output.c_str(), result.samples,
              result.samples == 1 ? "" : "s");
  return 0;
}

}  // namespace

std::vector<Command> addExportCommands(CLI::App& app) {
  CLI::App* exportCommand = app.add_subcommand("export", "Write files for Blender, Nuke and Houdini (docs/export.md)");
  exportCommand->require_subcommand(1);

  auto camera = std::make_shared<CameraOptions>();
  CLI::App* cameraCommand =
      exportCommand->add_subcommand("camera", "The timeline's camera, baked to one sample per frame");
  cameraCommand->add_option("timeline", camera->request.timeline, "Timeline YAML file")->required();
  cameraCommand
      ->add_option("-o,--output", camera->request.output,
                   "Camera file: .glb or .gltf (glTF 2.0), .chan (Nuke), .usda (USD ASCII)")
      ->required();
  camera->framesOption =
      cameraCommand->add_option("--frames", camera->frames, "Frames to export, e.g. 0-47 or 0-239:10 (default: all)");
  addSetOption(*cameraCommand, camera->set);
  cameraCommand->add_flag("--overwrite", camera->request.overwrite, "Replace the file if it exists (else refused)");
  return {{cameraCommand, [camera] { return runExportCamera(*camera); }}};
}

}  // namespace fracaleido::cli
