#include "job/export_mesh_job.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/errors.h"
#include "core/version.h"
#include "export/mesh_files.h"
#include "export/narrow_band.h"
#include "export/simplify.h"
#include "export/surface_nets.h"
#include "export/volume_file.h"
#include "gpu/context.h"
#include "job/frame_spec.h"
#include "job/time_flag.h"
#include "output/atomic_file.h"
#include "output/frame_pattern.h"
#include "render/distance_sampler.h"
#include "scene/albedo.h"
#include "shader/compiler.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

namespace fs = std::filesystem;
using exporting::Band;
using exporting::Mesh;
using exporting::VoxelGrid;

constexpr int kMaxVoxelsAcross = 8192;   // along any axis
constexpr int kCoarseBlocksAcross = 64;  // the search for the automatic bounds (512 voxels across)
// The DE at which the automatic bounds' sphere is drawn; larger than any iso level used.
constexpr float kBoundsThreshold = 0.1f;
constexpr size_t kVertexBatch = size_t{1} << 20;

enum class MeshFormat { Ply, Obj, Gltf, Vdb };

MeshFormat meshFormatOf(const fs::path& path, bool volume) {
  const std::string extension = path.extension().string();
  if (volume) {
    if (extension == ".vdb") return MeshFormat::Vdb;
    throw UsageError("-o", "'" + path.string() + "': expected a volume file ending in .vdb");
  }
  if (extension == ".vdb")
    throw UsageError("-o", "'" + path.string() + "' is a volume: fracaleido export volume writes .vdb");
  if (extension == ".ply") return MeshFormat::Ply;
  if (extension == ".obj") return MeshFormat::Obj;
  if (extension == ".glb" || extension == ".gltf") return MeshFormat::Gltf;
  throw UsageError("-o", "'" + path.string() + "': expected a mesh file ending in .ply, .obj, .glb or .gltf");
}

class DeviceField : public exporting::DistanceField {
 public:
  DeviceField(gpu::Context& context, const shader::ShaderCompiler& compiler, const fractal::FractalParams& params)
      : sampler_(context, compiler, params) {}
  std::vector<float> atBlockCorners(glm::vec3 origin, float voxel, std::span<const glm::ivec3> blocks,
                                    int side) override {
    return sampler_.atBlockCorners(origin, voxel, blocks, side);
  }
  std::vector<float> atPoints(std::span<const glm::vec3> points) override { return sampler_.atPoints(points); }

 private:
  render::DistanceSampler sampler_;
};

struct Box {
  glm::vec3 low, high;
};

std::string gib(uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GiB", static_cast<double>(bytes) / static_cast<double>(1ull << 30));
  return text;
}

std::string number(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", static_cast<double>(value));
  return text;
}

uint64_t defaultMemoryLimit() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  return static_cast<uint64_t>(pages) * static_cast<uint64_t>(pageSize) / 4 * 3;
}

// The box of the blocks of a coarse band (kCoarseBlocksAcross along the box's largest side)
// that may hold surface; nullopt when none may.
std::optional<Box> coarseBandBox(exporting::DistanceField& field, const Box& box) {
  const glm::vec3 extent = box.high - box.low;
  const float voxel = std::max({extent.x, extent.y, extent.z}) / (kCoarseBlocksAcross * exporting::kBlockCells);
  const VoxelGrid coarse{box.low, voxel, glm::max(glm::ivec3(glm::ceil(extent / (voxel * exporting::kBlockCells))), 1)};
  const std::vector<glm::ivec3> blocks = exporting::findBandBlocks(field, coarse, 0.5f * voxel);
  if (blocks.empty()) return std::nullopt;
  glm::ivec3 first = blocks[0], last = blocks[0];
  for (const glm::ivec3& b : blocks) {
    first = glm::min(first, b);
    last = glm::max(last, b);
  }
  const float side = exporting::kBlockCells * voxel;
  return Box{coarse.origin + glm::vec3(first) * side, coarse.origin + glm::vec3(last + 1) * side};
}

// The box the surface lies in: a coarse band over the cube of the fractal's bounding sphere,
// then another over what that kept (each pass's margin is a fraction of its blocks' size).
Box automaticBounds(exporting::DistanceField& field, const fractal::FractalParams& params) {
  const float radius = fractal::boundingRadius(params, kBoundsThreshold);
  if (radius <= 0)
    throw UsageError("--bounds",
                     "no bound is known for this fractal's extent (its scale or operators allow any size): give "
                     "--bounds x0,y0,z0,x1,y1,z1");
  std::optional<Box> box = coarseBandBox(field, {glm::vec3(-radius), glm::vec3(radius)});
  if (box) box = coarseBandBox(field, *box);
  if (!box)
    throw UsageError("export mesh", "the fractal has no surface inside its bounding sphere (radius " + number(radius) +
                                        ") at this time");
  return *box;
}

Box requestedBounds(const std::array<float, 6>& b) {
  const Box box{{b[0], b[1], b[2]}, {b[3], b[4], b[5]}};
  if (!std::all_of(b.begin(), b.end(), [](float v) { return std::isfinite(v); }))
    throw UsageError("--bounds", "expected six finite numbers");
  if (!glm::all(glm::lessThan(box.low, box.high)))
    throw UsageError("--bounds", "each of x0, y0, z0 must be below x1, y1, z1");
  return box;
}

VoxelGrid gridFor(const Box& box, float voxel) {
  const glm::vec3 extent = box.high - box.low;
  const float largest = std::max({extent.x, extent.y, extent.z});
  const glm::vec3 voxels = glm::ceil(extent / voxel);
  if (std::max({voxels.x, voxels.y, voxels.z}) > kMaxVoxelsAcross)
    throw UsageError("--voxel", number(voxel) + " makes " +
                                    std::to_string(static_cast<long>(std::max({voxels.x, voxels.y, voxels.z}))) +
                                    " voxels across the bounds (at most " + std::to_string(kMaxVoxelsAcross) +
                                    "): give --voxel " + number(largest / kMaxVoxelsAcross) + " or larger");
  const glm::ivec3 blocks = glm::max(glm::ivec3(glm::ceil(voxels / static_cast<float>(exporting::kBlockCells))), 1);
  return {box.low, voxel, blocks};
}

// Onto the surface DE = iso along the DE's gradient (one Newton step, kept inside the vertex's
// own voxel: a vertex that left it could land on a neighbour's, which folds the triangles
// between them), the gradient's direction as the normal, the colouring's albedo as the colour.
void finishVertices(exporting::DistanceField& field, const scene::FrameState& state, const VoxelGrid& grid, float iso,
                    Mesh& mesh, const std::function<void(double)>& progress) {
  const float voxel = grid.voxel;
  const float h = voxel * 0.25f;
  const glm::vec3 steps[6] = {{h, 0, 0}, {-h, 0, 0}, {0, h, 0}, {0, -h, 0}, {0, 0, h}, {0, 0, -h}};
  mesh.normals.resize(mesh.positions.size());
  for (size_t first = 0; first < mesh.positions.size(); first += kVertexBatch) {
    const size_t count = std::min(kVertexBatch, mesh.positions.size() - first);
    std::vector<glm::vec3> points;
    points.reserve(count * 7);
    for (size_t v = first; v < first + count; ++v) {
      points.push_back(mesh.positions[v]);
      for (const glm::vec3& s : steps) points.push_back(mesh.positions[v] + s);
    }
    const std::vector<float> de = field.atPoints(points);
    for (size_t i = 0; i < count; ++i) {
      const float* d = &de[7 * i];
      const glm::vec3 g = glm::vec3(d[1] - d[2], d[3] - d[4], d[5] - d[6]) / (2 * h);
      const float slope2 = glm::dot(g, g);
      if (slope2 <= 0) continue;  // a flat spot: the mass point stays, the normal is found below
      glm::vec3& p = mesh.positions[first + i];
      const glm::vec3 cell = grid.origin + glm::floor((p - grid.origin) / voxel) * voxel;  // the mass point's voxel
      p = glm::clamp(p - (d[0] - iso) / slope2 * g, cell, cell + voxel);
      mesh.normals[first + i] = g / std::sqrt(slope2);
    }
    if (progress) progress(static_cast<double>(first + count) / static_cast<double>(mesh.positions.size()));
  }
  // Where the gradient vanished, the normal of the faces around the vertex.
  std::vector<glm::vec3> faceSum(mesh.positions.size(), glm::vec3(0));
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                    c = mesh.positions[mesh.indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    for (size_t k = 0; k < 3; ++k) faceSum[mesh.indices[t + k]] += n;
  }
  for (size_t v = 0; v < mesh.normals.size(); ++v)
    if (mesh.normals[v] == glm::vec3(0))
      mesh.normals[v] = glm::length(faceSum[v]) > 0 ? glm::normalize(faceSum[v]) : glm::vec3(0, 0, 1);

  // Albedo from the CPU twin of the colouring, on every core.
  mesh.colors.resize(mesh.positions.size());
  const fractal::DistanceEstimator de(state.fractal);
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> workers;
  for (unsigned w = 0; w < threads; ++w)
    workers.emplace_back([&, w] {
      for (size_t v = w; v < mesh.positions.size(); v += threads)
        mesh.colors[v] = scene::albedoAt(de, state.coloring, mesh.positions[v]);
    });
  for (std::thread& worker : workers) worker.join();
}

struct Plan {
  MeshFormat format;
  std::vector<int> frames;  // empty: one mesh at `timeSeconds`
  std::optional<output::FramePattern> pattern;
  double timeSeconds = 0;
};

}  // namespace

MeshExportResult exportMesh(const MeshExportRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  if (request.simplify && !(*request.simplify > 0 && *request.simplify <= 1))
    throw UsageError("--simplify", "must be above 0 and at most 1 (the fraction of triangles kept), got " +
                                       number(*request.simplify));
  if (request.volume && !(request.bandVoxels >= 1 && request.bandVoxels <= 64))
    throw UsageError("--band", "must be between 1 and 64 voxels, got " + number(request.bandVoxels));
  if (!request.voxel && !(request.voxelsAcross >= 8 && request.voxelsAcross <= kMaxVoxelsAcross))
    throw UsageError("--voxels", "must be between 8 and " + std::to_string(kMaxVoxelsAcross) + ", got " +
                                     std::to_string(request.voxelsAcross));
  if (request.voxel && !(*request.voxel > 0))
    throw UsageError("--voxel", "must be above 0 (world units), got " + number(*request.voxel));
  const Box requested = request.bounds ? requestedBounds(*request.bounds) : Box{};

  const timeline::Timeline timeline = timeline::loadTimelineFile(request.timeline, request.overrides);
  Plan plan{meshFormatOf(request.output, request.volume), {}, {}, 0};
  if (request.frames) {
    if (request.output.find('#') == std::string::npos && request.output.find('%') == std::string::npos)
      throw UsageError("-o", "with --frames, -o is a pattern with #### for the frame number, e.g. 'shape_####" +
                                 fs::path(request.output).extension().string() + "'");
    plan.pattern = output::FramePattern::parse(request.output);
    plan.frames = parseFrameSpec(*request.frames, timeline::frameCount(timeline));
  } else if (request.frame) {
    const int last = timeline::frameCount(timeline) - 1;
    if (*request.frame > last)
      throw UsageError("--frame", "frame " + std::to_string(*request.frame) +
                                      " is past the last frame of the timeline (" + std::to_string(last) + ")");
    plan.timeSeconds = timeline::frameTime(timeline, *request.frame);
  } else {
    plan.timeSeconds = request.timeSeconds.value_or(0);
    checkTimeFlag(timeline, plan.timeSeconds);
  }
  // Every file is checked before any work.
  std::vector<std::pair<int, fs::path>> files;
  if (plan.pattern) {
    for (const int f : plan.frames) files.emplace_back(f, plan.pattern->pathFor(f));
  } else {
    files.emplace_back(request.frame.value_or(timeline::evaluate(timeline, plan.timeSeconds).frame),
                       fs::path(request.output));
  }
  for (const auto& [frame, path] : files) output::refuseToReplace(path, request.overwrite);
  output::checkOutputFolder(files.front().second.parent_path(), "-o");
  std::vector<scene::FrameState> states;
  for (const auto& [frame, path] : files)
    states.push_back(
        timeline::evaluate(timeline, plan.pattern ? timeline::frameTime(timeline, frame) : plan.timeSeconds));

  MeshExportResult result;
  for (const timeline::Warning& warning : timeline.warnings) result.warnings.push_back(warning.text());
  const uint64_t memoryLimit = request.memoryLimit ? request.memoryLimit : defaultMemoryLimit();
  gpu::Context context(gpu::ContextOptions{request.device.device, request.device.validation});
  const shader::ShaderCompiler compiler;
  const auto report = [&](const std::string& stage, double fraction) {
    if (request.progress) request.progress(stage, fraction);
  };

  for (size_t i = 0; i < files.size(); ++i) {
    const scene::FrameState& state = states[i];
    DeviceField field(context, compiler, state.fractal);
    const Box box = request.bounds ? requested : automaticBounds(field, state.fractal);
    const glm::vec3 extent = box.high - box.low;
    const float voxel =
        request.voxel.value_or(std::max({extent.x, extent.y, extent.z}) / static_cast<float>(request.voxelsAcross));
    const VoxelGrid grid = gridFor(box, voxel);
    const float iso = 0.5f * voxel;  // docs/export.md: the level set half a voxel above the fractal

    const size_t gridBlocks =
        static_cast<size_t>(grid.blocks.x) * static_cast<size_t>(grid.blocks.y) * static_cast<size_t>(grid.blocks.z);
    std::vector<glm::ivec3> blocks = exporting::findBandBlocks(field, grid, iso, [&](const exporting::BandProgress& p) {
      report("finding the surface", p.level == 0 ? 1.0 : 0.0);
    });
    const uint64_t bytes = exporting::bandBytes(blocks.size()) +
                           exporting::writerCopyBytes(blocks.size(), plan.format == MeshFormat::Gltf,
                                                      fs::path(request.output).extension() == ".gltf");
    if (bytes > memoryLimit) {
      // The band's memory follows the surface's area: it falls with the voxel size squared.
      const float suggested = voxel * std::sqrt(static_cast<float>(bytes) / static_cast<float>(memoryLimit)) * 1.1f;
      throw UsageError(request.voxel ? "--voxel" : "--voxels",
                       "the surface at voxel " + number(voxel) + " needs " + gib(bytes) + " (" +
                           std::to_string(blocks.size()) + " blocks of 8^3 voxels), more than the " + gib(memoryLimit) +
                           " allowed: give --voxel " + number(suggested) + " or larger");
    }
    const size_t bandBlocks = blocks.size();
    Mesh mesh;
    exporting::SurfaceStats surfaceStats;
    {  // the samples go as soon as the surface is out of them
      const Band band = exporting::sampleBand(field, grid, iso, std::move(blocks), [&](size_t done) {
        report("sampling the distance estimator", static_cast<double>(done) / static_cast<double>(bandBlocks));
      });
      mesh = exporting::extractSurface(band, &surfaceStats);
    }
    report("extracting the surface", 1.0);
    if (surfaceStats.openQuads > 0)
      result.warnings.push_back("fracaleido: warning: --bounds: the bounds cut the surface at frame " +
                                std::to_string(files[i].first) + ": the mesh is open there (" +
                                std::to_string(surfaceStats.openQuads) + " quads left out)" +
                                (request.volume ? ", and an open surface has no inside for the level set's sign" : ""));
    finishVertices(field, state, grid, iso, mesh, [&](double f) { report("normals and colours", f); });
    exporting::weldCoincidentVertices(mesh);
    if (mesh.indices.empty())
      throw UsageError("export mesh", "no surface inside the bounds at frame " + std::to_string(files[i].first) +
                                          (request.bounds ? " (--bounds)" : ""));
    if (request.simplify) exporting::simplifyMesh(mesh, *request.simplify, 2 * voxel);

    const exporting::MeshFileInfo info{std::string("Fracaleido ") + kVersion, timeline.displayPath, state.timeSeconds,
                                       voxel, exporting::upAxisOf(state.camera.up)};
    const fs::path& path = files[i].second;
    switch (plan.format) {
      case MeshFormat::Ply:
        exporting::writePlyMesh(path, mesh, info);
        break;
      case MeshFormat::Obj:
        exporting::writeObjMesh(path, mesh, info);
        break;
      case MeshFormat::Gltf:
        exporting::writeGltfMesh(path, mesh, info);
        break;
      case MeshFormat::Vdb:
        exporting::writeVdbVolume(path, mesh, info, request.bandVoxels);
        break;
    }
    const auto [low, high] = exporting::bounds(mesh);
    const size_t vertices = mesh.positions.size();
    mesh.positions = {};  // written: only the triangles are counted from here
    mesh.normals = {};
    mesh.colors = {};
    result.files.push_back({path, files[i].first, vertices, mesh.triangles(), low, high,
                            exporting::countEdges(mesh.indices), bandBlocks, gridBlocks});
    result.voxel = voxel;
    result.boundsLow = box.low;
    result.boundsHigh = box.high;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace fracaleido::job
