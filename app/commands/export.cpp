#include <unistd.h>

#include <cstdio>
#include <memory>

#include "commands/command.h"
#include "core/errors.h"
#include "core/number_text.h"
#include "job/export_camera_job.h"
#include "job/export_mesh_job.h"

namespace fracaleido::cli {
namespace {

struct CameraOptions {
  job::CameraExportRequest request;
  std::string frames, resolution;
  CLI::Option* framesOption = nullptr;
  SetOptions set;
};

int runExportCamera(CameraOptions& options) {
  job::CameraExportRequest& request = options.request;
  request.overrides = options.set.overrides();
  if (!options.resolution.empty()) {  // the aspect ratio of the renders the camera is matched to
    const glm::ivec2 size = parseResolution(options.resolution);
    request.overrides.push_back({"output.resolution",
                                 "[" + std::to_string(size.x) + ", " + std::to_string(size.y) + "]",
                                 "--resolution " + options.resolution});
  }
  if (options.framesOption->count() > 0) request.frames = options.frames;
  const job::CameraExportResult result = job::exportCamera(request);
  for (const std::string& warning : result.warnings) std::fprintf(stderr, "%s\n", warning.c_str());
  std::printf("wrote %s (camera, %d frame%s)\n", request.output.c_str(), result.samples,
              result.samples == 1 ? "" : "s");
  return 0;
}

struct MeshOptions {
  job::MeshExportRequest request;
  TimeOrFrame when;
  std::string frames, voxel, bounds, simplify, maxMemory;
  CLI::Option* framesOption = nullptr;
  SetOptions set;
  DeviceOptions device;
};

float parseNumber(const std::string& text, const std::string& flag) {
  try {
    size_t used = 0;
    const float value = std::stof(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw UsageError(flag, "expected a number, got '" + text + "'");
}

std::array<float, 6> parseBounds(const std::string& text) {
  const UsageError bad("--bounds", "expected auto or six numbers x0,y0,z0,x1,y1,z1, got '" + text + "'");
  std::vector<std::string> parts{""};
  for (const char c : text) {
    if (c == ',') {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  if (parts.size() != 6) throw bad;
  std::array<float, 6> b{};
  for (size_t i = 0; i < 6; ++i) {
    try {
      b[i] = parseNumber(parts[i], "--bounds");
    } catch (const UsageError&) {
      throw bad;
    }
  }
  return b;
}

// A line that redraws itself on a terminal; nothing when stderr is a file (a farm's log).
void drawProgress(const std::string& stage, double fraction) {
  static std::string last;
  const std::string line = "export: " + stage + " " + std::to_string(static_cast<int>(fraction * 100)) + " %";
  if (line == last) return;
  last = line;
  std::fprintf(stderr, "\r%-60s", line.c_str());
  std::fflush(stderr);
}

int runExportMesh(MeshOptions& options) {
  job::MeshExportRequest& request = options.request;
  const bool framesGiven = options.framesOption->count() > 0;
  if (options.when.timeGiven() + options.when.frameGiven() + framesGiven != 1)
    throw UsageError(request.volume ? "export volume" : "export mesh",
                     "give exactly one of --time, --frame or --frames");
  if (framesGiven) {
    request.frames = options.frames;
  } else {
    options.when.resolve(request.timeSeconds, request.frame);
  }
  request.overrides = options.set.overrides();
  request.device = {options.device.device, options.device.validation};
  if (!options.voxel.empty()) request.voxel = parseNumber(options.voxel, "--voxel");
  if (!options.simplify.empty()) request.simplify = parseNumber(options.simplify, "--simplify");
  if (!options.bounds.empty() && options.bounds != "auto") request.bounds = parseBounds(options.bounds);
  if (!options.maxMemory.empty()) {
    const float gib = parseNumber(options.maxMemory, "--max-memory");
    if (!(gib > 0)) throw UsageError("--max-memory", "must be above 0 (GiB), got '" + options.maxMemory + "'");
    request.memoryLimit = static_cast<uint64_t>(static_cast<double>(gib) * static_cast<double>(1ull << 30));
  }
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  if (terminal) request.progress = drawProgress;
  const job::MeshExportResult result = job::exportMesh(request);
  if (terminal) std::fprintf(stderr, "\r%-60s\r", "");
  for (const std::string& warning : result.warnings) std::fprintf(stderr, "%s\n", warning.c_str());
  for (const job::MeshFileResult& f : result.files) {
    const size_t edges = f.edges.shared + f.edges.border + f.edges.crowded;
    const std::string what =
        request.volume ? "a level set " + shortestNumber(request.bandVoxels) + " voxels each side of a surface of " +
                             std::to_string(f.triangles) + " triangles"
                       : std::to_string(f.triangles) + " triangles, " + std::to_string(f.vertices) + " vertices";
    std::printf(
        "wrote %s (frame %d: %s; %.3f %% of edges shared by two triangles; bounds [%g, %g, %g]..[%g, %g, %g])\n",
        f.path.c_str(), f.frame, what.c_str(),
        edges ? 100.0 * static_cast<double>(f.edges.shared) / static_cast<double>(edges) : 100.0,
        static_cast<double>(f.low.x), static_cast<double>(f.low.y), static_cast<double>(f.low.z),
        static_cast<double>(f.high.x), static_cast<double>(f.high.y), static_cast<double>(f.high.z));
  }
  const job::MeshFileResult& last = result.files.back();
  std::printf("voxel %g; %zu of %zu blocks of 8^3 voxels sampled (the narrow band); %.2f s\n",
              static_cast<double>(result.voxel), last.bandBlocks, last.gridBlocks, result.seconds);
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
  addFpsOption(*cameraCommand, camera->set);
  cameraCommand->add_option("--resolution", camera->resolution,
                            "The renders' resolution, WIDTHxHEIGHT, as render --resolution (the aspect ratio)");
  cameraCommand->add_flag("--overwrite", camera->request.overwrite, "Replace the file if it exists (else refused)");

  const auto addShapeCommand = [&](const std::string& name, bool volume) {
    auto shape = std::make_shared<MeshOptions>();
    shape->request.volume = volume;
    CLI::App* command = exportCommand->add_subcommand(
        name, volume ? "The fractal's surface as an OpenVDB level set" : "The fractal's surface as a triangle mesh");
    command->add_option("timeline", shape->request.timeline, "Timeline YAML file")->required();
    addTimeOrFrameOptions(*command, shape->when, "Time of the shape");
    shape->framesOption =
        command->add_option("--frames", shape->frames,
                            std::string("One file per frame, e.g. 0-47: -o is then a pattern such as 'shape_####.") +
                                (volume ? "vdb'" : "ply'"));
    shape->framesOption->excludes(shape->when.timeOption)->excludes(shape->when.frameOption);
    command
        ->add_option("-o,--output", shape->request.output,
                     volume ? "Volume file: .vdb" : "Mesh file: .ply, .obj, .glb or .gltf")
        ->required();
    CLI::Option* voxel = command->add_option("--voxel", shape->voxel, "Voxel size in world units");
    command
        ->add_option("--voxels", shape->request.voxelsAcross, "Or voxels across the bounds' largest side (default 256)")
        ->excludes(voxel);
    command->add_option("--bounds", shape->bounds, "auto (default: found from the DE) or x0,y0,z0,x1,y1,z1");
    if (volume) {
      command->add_option("--band", shape->request.bandVoxels, "Voxels of the level set's band each side (default 3)");
    } else {
      command->add_option("--simplify", shape->simplify,
                          "Keep this fraction of the triangles (0..1], within two voxels of the surface");
    }
    command->add_option("--max-memory", shape->maxMemory,
                        "GiB the surface's samples may take (default: three quarters of the machine's memory)");
    addSetOption(*command, shape->set);
    addDeviceOptions(*command, shape->device);
    command->add_flag("--overwrite", shape->request.overwrite, "Replace the file(s) if they exist (else refused)");
    command->footer("Give exactly one of --time, --frame and --frames.");
    return Command{command, [shape] { return runExportMesh(*shape); }};
  };
  return {{cameraCommand, [camera] { return runExportCamera(*camera); }},
          addShapeCommand("mesh", false),
          addShapeCommand("volume", true)};
}

}  // namespace fracaleido::cli
