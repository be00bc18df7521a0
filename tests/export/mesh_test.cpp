// Mesh export without a device: the narrow band and surface nets over CPU distance fields (a
// sphere, where the answer is known, and the Menger sponge's CPU DE), the writers read back.
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "../output/scratch_dir.h"
#include "export/mesh_files.h"
#include "export/narrow_band.h"
#include "export/simplify.h"
#include "export/surface_nets.h"
#include "fractal/distance_estimator.h"
#include "fractal/operator.h"

namespace fracaleido::exporting {
namespace {

// Any point function as a DistanceField, counting its evaluations.
class CpuField : public DistanceField {
 public:
  explicit CpuField(std::function<float(glm::vec3)> f) : f_(std::move(f)) {}
  std::vector<float> atBlockCorners(glm::vec3 origin, float voxel, std::span<const glm::ivec3> blocks,
                                    int side) override {
    std::vector<float> out;
    for (const glm::ivec3& b : blocks)
      for (int z = 0; z < side; ++z)
        for (int y = 0; y < side; ++y)
          for (int x = 0; x < side; ++x)
            out.push_back(f_(origin + glm::vec3(b * (side - 1) + glm::ivec3(x, y, z)) * voxel));
    evaluations += out.size();
    return out;
  }
  std::vector<float> atPoints(std::span<const glm::vec3> points) override {
    std::vector<float> out;
    for (const glm::vec3& p : points) out.push_back(f_(p));
    evaluations += out.size();
    return out;
  }
  size_t evaluations = 0;

 private:
  std::function<float(glm::vec3)> f_;
};

// Distance to a ball of radius 0.8 about (0.1, 0, 0), clamped at 0 inside: positive like a DE.
float ball(glm::vec3 p) { return std::max(0.0f, glm::length(p - glm::vec3(0.1f, 0, 0)) - 0.8f); }

VoxelGrid cube(float half, float voxel) {
  const int blocks = static_cast<int>(std::ceil(2 * half / voxel / kBlockCells));
  return {glm::vec3(-half), voxel, glm::ivec3(blocks)};
}

std::vector<glm::ivec3> everyBlock(const VoxelGrid& grid) {
  std::vector<glm::ivec3> blocks;
  for (int z = 0; z < grid.blocks.z; ++z)
    for (int y = 0; y < grid.blocks.y; ++y)
      for (int x = 0; x < grid.blocks.x; ++x) blocks.emplace_back(x, y, z);
  return blocks;
}

}  // namespace

TEST(SurfaceNets, ABallIsClosedAndOnItsLevelSet) {
  CpuField field(ball);
  const VoxelGrid grid = cube(1.2f, 0.05f);
  const float iso = 0.025f;
  const Band band = sampleBand(field, grid, iso, findBandBlocks(field, grid, iso));
  const Mesh mesh = extractSurface(band);
  ASSERT_GT(mesh.triangles(), 1000u);
  const EdgeCounts edges = countEdges(mesh.indices);
  EXPECT_EQ(edges.border, 0u) << "closed";
  EXPECT_EQ(edges.crowded, 0u) << "manifold";
  // Every vertex within a tenth of a voxel of the level set |p - c| = 0.8 + iso (mass points
  // of linear crossings sit a little inside a curved surface).
  float worst = 0;
  for (const glm::vec3& p : mesh.positions)
    worst = std::max(worst, std::abs(glm::length(p - glm::vec3(0.1f, 0, 0)) - 0.825f));
  EXPECT_LT(worst, 0.1f * grid.voxel);
  // Outward: the triangles' normals point away from the centre.
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                    c = mesh.positions[mesh.indices[t + 2]];
    ASSERT_GT(glm::dot(glm::cross(b - a, c - a), a - glm::vec3(0.1f, 0, 0)), 0.0f) << "triangle " << t / 3;
  }
}

TEST(NarrowBand, KeepsEveryBlockTheSurfaceCrossesAndFewOthers) {
  // The Menger sponge's own DE (timelines/menger-sponge.yaml at 4 iterations): the band's mesh
  // is the mesh of every block, for a fraction of the samples.
  fractal::FractalParams params;
  params.iterations = 4;
  params.scale = 3;
  params.offset = glm::vec3(-2);
  for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)})
    params.operators.push_back(fractal::makeOperator("plane_fold", {n}));
  for (const glm::vec3 n : {glm::vec3(1, -1, 0), glm::vec3(1, 0, -1), glm::vec3(0, 1, -1)})
    params.operators.push_back(fractal::makeOperator("plane_fold", {glm::normalize(n)}));
  params.operators.push_back(fractal::makeOperator("plane_fold", {glm::vec3(0, 0, 1), 1.0f / 3.0f}));
  const fractal::DistanceEstimator de(params);
  CpuField field([&](glm::vec3 p) { return de(p); });
  const VoxelGrid grid = cube(2.0f, 0.03f);  // the sponge fills [-1, 1]^3: an eighth of the bounds
  const float iso = 0.015f;

  const std::vector<glm::ivec3> band = findBandBlocks(field, grid, iso);
  const Mesh sparse = extractSurface(sampleBand(field, grid, iso, band));
  const Mesh dense = extractSurface(sampleBand(field, grid, iso, everyBlock(grid)));
  EXPECT_EQ(sparse.positions.size(), dense.positions.size());
  EXPECT_EQ(sparse.triangles(), dense.triangles());
  EXPECT_LT(band.size() * 2, everyBlock(grid).size()) << "the band skips the empty space";
  const EdgeCounts edges = countEdges(sparse.indices);
  EXPECT_EQ(edges.border, 0u);
  EXPECT_GT(static_cast<double>(edges.shared) / static_cast<double>(edges.shared + edges.crowded), 0.99);
}

TEST(MeshFiles, PlyReadsBackVertexForVertex) {
  CpuField field(ball);
  const VoxelGrid grid = cube(1.2f, 0.1f);
  Mesh mesh = extractSurface(sampleBand(field, grid, 0.05f, everyBlock(grid)));
  mesh.normals.assign(mesh.positions.size(), glm::vec3(0, 0, 1));
  mesh.colors.assign(mesh.positions.size(), glm::vec3(0.5f, 0.2f, 1.0f));
  output::testing::ScratchDir dir;
  writePlyMesh(dir / "m.ply", mesh, {"Fracaleido test", "t.yaml", 1.5, 0.1f, UpAxis::Y});
  std::ifstream in(dir / "m.ply", std::ios::binary);
  std::string line, headerText;
  while (std::getline(in, line) && line != "end_header") headerText += line + "\n";
  EXPECT_NE(headerText.find("comment Fracaleido test; timeline t.yaml; time 1.5 s; voxel 0.1\n"), std::string::npos);
  EXPECT_NE(headerText.find("element vertex " + std::to_string(mesh.positions.size()) + "\n"), std::string::npos);
  EXPECT_NE(headerText.find("element face " + std::to_string(mesh.triangles()) + "\n"), std::string::npos);
  float xyz[6];
  uint8_t rgb[3];
  in.read(reinterpret_cast<char*>(xyz), sizeof xyz);
  in.read(reinterpret_cast<char*>(rgb), sizeof rgb);
  EXPECT_EQ(glm::vec3(xyz[0], xyz[1], xyz[2]), mesh.positions[0]);
  EXPECT_EQ(rgb[0], 188) << "sRGB-encoded 0.5";
  EXPECT_EQ(rgb[2], 255);
}

TEST(Simplify, KeepsTheShapeWithFewerTriangles) {
  CpuField field(ball);
  const VoxelGrid grid = cube(1.2f, 0.03f);
  Mesh mesh = extractSurface(sampleBand(field, grid, 0.015f, everyBlock(grid)));
  mesh.normals.assign(mesh.positions.size(), glm::vec3(0, 0, 1));
  mesh.colors.assign(mesh.positions.size(), glm::vec3(1));
  const size_t before = mesh.triangles();
  const size_t after = simplifyMesh(mesh, 0.25f, 2 * grid.voxel);
  EXPECT_LT(after, before / 3);
  EXPECT_EQ(mesh.positions.size(), mesh.normals.size());
  EXPECT_EQ(mesh.positions.size(), mesh.colors.size());
  for (const glm::vec3& p : mesh.positions) EXPECT_NEAR(glm::length(p - glm::vec3(0.1f, 0, 0)), 0.815f, 2 * grid.voxel);
  EXPECT_EQ(countEdges(mesh.indices).border, 0u) << "still closed";
}

}  // namespace fracaleido::exporting
