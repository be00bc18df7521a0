// `fracaleido export mesh` end to end on lavapipe: every vertex of the exported sponge lies
// within one voxel of the surface by the CPU distance estimator, the mesh is manifold where the
// surface is, its colours are the colouring's, and bad requests are refused before any work.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

#include "fractal/distance_estimator.h"
#include "run_command.h"
#include "scene/albedo.h"
#include "timeline/timeline.h"

namespace fracaleido::testing {
namespace {

namespace fs = std::filesystem;

struct Ply {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::u8vec3> colors;
  std::vector<uint32_t> indices;
};

// The binary PLY that export mesh writes (x y z nx ny nz float, red green blue uchar, faces).
Ply readPly(const fs::path& path) {
  const std::string bytes = readWholeFile(path);
  const size_t body = bytes.find("end_header\n") + 11;
  const std::string header = bytes.substr(0, body);
  const auto count = [&](const std::string& element) {
    return std::stoul(header.substr(header.find("element " + element + " ") + element.size() + 9));
  };
  Ply ply;
  const size_t vertices = count("vertex"), faces = count("face");
  const char* p = bytes.data() + body;
  for (size_t v = 0; v < vertices; ++v, p += 27) {
    float f[6];
    std::memcpy(f, p, sizeof f);
    ply.positions.emplace_back(f[0], f[1], f[2]);
    ply.normals.emplace_back(f[3], f[4], f[5]);
    ply.colors.emplace_back(static_cast<uint8_t>(p[24]), static_cast<uint8_t>(p[25]), static_cast<uint8_t>(p[26]));
  }
  for (size_t t = 0; t < faces; ++t, p += 13) {
    int32_t i[3];
    std::memcpy(i, p + 1, sizeof i);
    for (const int32_t k : i) ply.indices.push_back(static_cast<uint32_t>(k));
  }
  return ply;
}

const std::string kSponge = std::string(FRACALEIDO_SOURCE_DIR) + "/timelines/menger-sponge.yaml";

}  // namespace

TEST(ExportMesh, TheSpongeWithinOneVoxelOfItsSurfaceAndManifold) {
  TempDir dir;
  const float voxel = 0.02f;
  const CommandResult result =
      runFracaleido("export mesh " + kSponge + " --time 0 --voxel 0.02 --set fractal.iterations=4 -o " +
                    (dir / "sponge.ply").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("voxel 0.02; "), std::string::npos) << result.out;
  const Ply ply = readPly(dir / "sponge.ply");
  ASSERT_GT(ply.positions.size(), 10000u);

  const std::vector<timeline::Override> fewer = {{"fractal.iterations", "4", ""}};
  const timeline::Timeline t = timeline::loadTimelineFile(kSponge, fewer);
  const scene::FrameState state = timeline::evaluate(t, 0);
  const fractal::DistanceEstimator de(state.fractal);
  float worst = 0;
  glm::vec3 low(1e9f), high(-1e9f);
  for (const glm::vec3& p : ply.positions) {
    worst = std::max(worst, de(p));
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  EXPECT_LT(worst, voxel) << "every vertex within one voxel of the surface by the CPU DE";
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(low[k], -1.0f, voxel) << "the sponge is the cube [-1, 1]^3";
    EXPECT_NEAR(high[k], 1.0f, voxel);
  }
  // Edges: each shared by two triangles, but where two parts of the sponge touch within a voxel.
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (size_t i = 0; i < ply.indices.size(); i += 3)
    for (size_t e = 0; e < 3; ++e) {
      const uint32_t a = ply.indices[i + e], b = ply.indices[i + (e + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  size_t two = 0, one = 0;
  for (const auto& [edge, n] : uses) {
    two += n == 2;
    one += n == 1;
  }
  EXPECT_EQ(one, 0u) << "closed: no border edges";
  EXPECT_GT(static_cast<double>(two) / static_cast<double>(uses.size()), 0.99);
  // The solid colour, sRGB-encoded, on every vertex; unit normals.
  const glm::vec3 albedo = scene::albedoAt(de, state.coloring, ply.positions[0]);
  for (size_t v = 0; v < ply.positions.size(); v += 97) {
    EXPECT_NEAR(glm::length(ply.normals[v]), 1.0f, 1e-4f);
    EXPECT_EQ(ply.colors[v], ply.colors[0]);
  }
  const double encoded = albedo.x <= 0.0031308f ? 12.92 * albedo.x : 1.055 * std::pow(albedo.x, 1 / 2.4) - 0.055;
  EXPECT_NEAR(ply.colors[0].x, 255 * encoded, 1.0) << "sRGB-encoded albedo";
}

TEST(ExportMesh, RefusesBeforeAnyWork) {
  TempDir dir;
  const std::string out = (dir / "m.ply").string();
  const auto run = [&](const std::string& more, const std::string& output) {
    return runFracaleido("export mesh " + kSponge + " " + more + " -o " + output);
  };
  struct Case {
    std::string flags, output, message;
  };
  const Case cases[] = {
      {"--time 0", (dir / "m.stl").string(),
       "fracaleido: error: -o: '" + (dir / "m.stl").string() +
           "': expected a mesh file ending in .ply, .obj, .glb or .gltf\n"},
      {"--time 0 --simplify 0", out,
       "fracaleido: error: --simplify: must be above 0 and at most 1 (the fraction of triangles kept), got 0\n"},
      {"--time 0 --voxel -1", out, "fracaleido: error: --voxel: must be above 0 (world units), got -1\n"},
      {"--time 0 --voxel 0.0001 --bounds -1,-1,-1,1,1,1", out,
       "fracaleido: error: --voxel: 0.0001 makes 20000 voxels across the bounds (at most 8192): give --voxel "
       "0.0002441 or larger\n"},
      {"--time 0 --bounds 1,2,3", out,
       "fracaleido: error: --bounds: expected auto or six numbers x0,y0,z0,x1,y1,z1, got '1,2,3'\n"},
      {"--time 0 --bounds 1,-1,-1,-1,1,1", out,
       "fracaleido: error: --bounds: each of x0, y0, z0 must be below x1, y1, z1\n"},
      {"--time 0 --bounds 1,2,3,4,5,6,7", out,
       "fracaleido: error: --bounds: expected auto or six numbers x0,y0,z0,x1,y1,z1, got '1,2,3,4,5,6,7'\n"},
      {"--time 0 --bounds -inf,-1,-1,1,1,1", out, "fracaleido: error: --bounds: expected six finite numbers\n"},
      {"--time 0 --bounds 5,5,5,6,6,6", out,
       "fracaleido: error: export mesh: no surface inside the bounds at frame 0 (--bounds)\n"},
      {"--frames 0", out,
       "fracaleido: error: -o: with --frames, -o is a pattern with #### for the frame number, e.g. "
       "'shape_####.ply'\n"},
      {"--time 0 --voxel 0.002 --max-memory 0.01", out, ""},
      {"", out, "fracaleido: error: export mesh: give exactly one of --time, --frame or --frames\n"},
  };
  for (const Case& c : cases) {
    const CommandResult result = run(c.flags, c.output);
    EXPECT_EQ(result.exitCode, 2) << c.flags << ": " << result.err;
    if (!c.message.empty()) {
      EXPECT_EQ(result.err, c.message) << c.flags;
    } else {
      EXPECT_NE(result.err.find("allowed: give --voxel "), std::string::npos) << result.err;
    }
    EXPECT_TRUE(fs::is_empty(dir.path())) << c.flags << " wrote something";
  }
}

TEST(ExportMesh, AMeshPerFrameByPattern) {
  TempDir dir;
  const CommandResult result = runFracaleido("export mesh " + std::string(FRACALEIDO_SOURCE_DIR) +
                                             "/timelines/sphere-fold-morph.yaml --frames 0,5 --voxel 0.05 -o " +
                                             (dir / "shape_####.obj").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(fs::exists(dir / "shape_0000.obj"));
  EXPECT_TRUE(fs::exists(dir / "shape_0005.obj"));
  const auto vertexLines = [](const std::string& text) { return text.substr(text.find("\nv ")); };
  EXPECT_NE(vertexLines(readWholeFile(dir / "shape_0000.obj")), vertexLines(readWholeFile(dir / "shape_0005.obj")))
      << "the shape morphs";
  const CommandResult again = runFracaleido("export mesh " + std::string(FRACALEIDO_SOURCE_DIR) +
                                            "/timelines/sphere-fold-morph.yaml --frames 0,5 --voxel 0.05 -o " +
                                            (dir / "shape_####.obj").string());
  EXPECT_EQ(again.exitCode, 2);
  EXPECT_EQ(again.err, "fracaleido: error: -o: '" + (dir / "shape_0000.obj").string() +
                           "' already exists: give --overwrite to replace it\n");
}

}  // namespace fracaleido::testing
