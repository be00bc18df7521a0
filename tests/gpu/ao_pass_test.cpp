// HBAO and its blur (render::AoPass) on G-buffers of known geometry, computed on the CPU and
// uploaded: a flat floor, a concave 90-degree valley and a convex 90-degree ridge, seen
// straight on. No fractal is involved, so what the AO should be is plain geometry.
#include "render/ao_pass.h"

#include <cmath>
#include <cstring>
#include <iostream>

#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>

#include "gpu_test_support.h"
#include "render/uniforms.h"
#include "scene/camera.h"

namespace fracaleido::render {
namespace {

using testing::GpuTest;

constexpr glm::ivec2 kSize{96, 64};
constexpr float kDepth = 4.0f;  // of the crease line x = 0, z = -kDepth

enum class Shape { Floor, Valley, Ridge };

// The camera at the origin looking down -z (up +y), fov 60: every shape below fills the view.
scene::FrameState wedgeFrame(float radius, int blurRadius) {
  scene::FrameState frame;
  frame.resolution = kSize;
  frame.camera.position = {0, 0, 0};
  frame.camera.lookAt = {0, 0, -1};
  frame.camera.up = {0, 1, 0};
  frame.camera.fovDegrees = 60;
  frame.ao.enabled = true;
  frame.ao.radius = radius;
  frame.ao.blurRadius = blurRadius;
  return frame;
}

// The surface z = -kDepth + slope * |x|: slope 0 a floor facing the camera, +1 a valley (its
// walls rise towards the camera), -1 a ridge.
float slopeOf(Shape shape) { return shape == Shape::Floor ? 0.0f : shape == Shape::Valley ? 1.0f : -1.0f; }

struct GBuffer {
  std::vector<float> surface, normal;  // rgba32f texels, as march.comp writes them
  std::vector<float> x;                // world x of each pixel's hit, for the tests to select by
};

GBuffer traceWedge(const scene::FrameState& frame, Shape shape) {
  const float a = slopeOf(shape);
  const scene::CameraBasis basis = scene::cameraBasis(frame.camera, frame.resolution);
  GBuffer g;
  for (int y = 0; y < kSize.y; ++y)
    for (int x = 0; x < kSize.x; ++x) {
      const glm::vec3 d = scene::primaryRay(basis, kSize, float(x) + 0.5f, float(y) + 0.5f);
      // On the side the ray points to: t d.z = -kDepth + a * side * t d.x.
      const float side = d.x >= 0 ? 1.0f : -1.0f;
      const float t = -kDepth / (d.z - a * side * d.x);
      const glm::vec3 p = t * d;
      const glm::vec3 n = glm::normalize(glm::vec3(-a * side, 0, 1));
      const float depth = t * glm::dot(d, basis.forward);
      g.surface.insert(g.surface.end(), {t, depth, 1.0f, 1.0f});
      g.normal.insert(g.normal.end(), {n.x, n.y, n.z, 0.0f});
      g.x.push_back(p.x);
    }
  return g;
}

class AoPassTest : public GpuTest {
 protected:
  // The AO image's x channel per pixel after the pass, which gives the same over the whole
  // tile as over a hit list of every pixel (in an order of its own: odd rows first).
  std::vector<float> run(const scene::FrameState& frame, const GBuffer& g) {
    const std::vector<float> overTile = runOnce(frame, g, false);
    EXPECT_EQ(overTile, runOnce(frame, g, true)) << "HBAO over the hit list";
    return overTile;
  }

  std::vector<float> runOnce(const scene::FrameState& frame, const GBuffer& g, bool overHitList) {
    gpu::Context& ctx = context();
    const auto w = static_cast<uint32_t>(kSize.x), h = static_cast<uint32_t>(kSize.y);
    gpu::Buffer uniforms = ctx.createBuffer(sizeof(abi::FrameUniforms), gpu::BufferUsage::UniformAndStorage);
    const abi::FrameUniforms u = packFrameUniforms(frame);
    std::memcpy(uniforms.bytes().data(), &u, sizeof u);
    gpu::Image surface = ctx.createImage(w, h), normal = ctx.createImage(w, h, gpu::ImagePrecision::Float16),
               ao = ctx.createImage(w, h, gpu::ImagePrecision::Float16),
               scratch = ctx.createImage(w, h, gpu::ImagePrecision::Float16);
    gpu::Buffer surfaceUpload = upload(g.surface), normalUpload = uploadHalf(g.normal);
    gpu::Buffer readback = ctx.createBuffer(ao.byteSize(), gpu::BufferUsage::Readback);
    std::vector<uint32_t> list(FRAC_HIT_LIST_HEADER, 0);
    for (int parity : {1, 0})
      for (int y = parity; y < kSize.y; y += 2)
        for (int x = 0; x < kSize.x; ++x) list.push_back(static_cast<uint32_t>(x) | static_cast<uint32_t>(y) << 16);
    const auto hits = static_cast<uint32_t>(list.size() - FRAC_HIT_LIST_HEADER);
    list[FRAC_HIT_LIST_COUNT] = hits;
    gpu::Buffer hitList = ctx.createBuffer(list.size() * sizeof(uint32_t), gpu::BufferUsage::StorageAndIndirect);
    std::memcpy(hitList.bytes().data(), list.data(), list.size() * sizeof(uint32_t));
    const AoPass pass(ctx, compiler(), uniforms, surface, normal, ao, scratch, hitList, 65535);
    PassClock clock(ctx);
    const abi::PassPush push{{0, 0, kSize.x, kSize.y}, {0.5f, 0.5f, 0, 1}, {0, 0, 0, 1}};  // stamp 1: the hits' w
    ctx.submit("AO of a known G-buffer", [&](gpu::Commands& commands) {
      clock.start(commands);
      commands.copyBufferToImage(surfaceUpload, surface);
      commands.copyBufferToImage(normalUpload, normal);
      pass.record(commands, push, frame.ao.blurRadius > 0, clock,
                  overHitList ? std::optional<uint32_t>(hits) : std::nullopt);
      commands.copyImageToBuffer(ao, readback);
    });
    GpuPassSeconds seconds;
    clock.collect(seconds);
    EXPECT_GT(seconds.hbao, 0.0) << "the HBAO dispatch has a GPU time";
    const auto* texels = reinterpret_cast<const uint16_t*>(readback.bytes().data());  // rgba16f
    std::vector<float> result;
    for (size_t i = 0; i < g.x.size(); ++i) result.push_back(glm::unpackHalf1x16(texels[4 * i]));
    return result;
  }

  gpu::Buffer upload(const std::vector<float>& texels) {
    gpu::Buffer buffer = context().createBuffer(texels.size() * sizeof(float), gpu::BufferUsage::Upload);
    std::memcpy(buffer.bytes().data(), texels.data(), texels.size() * sizeof(float));
    return buffer;
  }

  // For an rgba16f image (the G-buffer's normal).
  gpu::Buffer uploadHalf(const std::vector<float>& texels) {
    std::vector<uint16_t> halves;
    for (float value : texels) halves.push_back(static_cast<uint16_t>(glm::packHalf1x16(value)));
    gpu::Buffer buffer = context().createBuffer(halves.size() * sizeof(uint16_t), gpu::BufferUsage::Upload);
    std::memcpy(buffer.bytes().data(), halves.data(), halves.size() * sizeof(uint16_t));
    return buffer;
  }
};

// Mean AO over the pixels whose hit lies at |x| in [from, to).
double meanAo(const std::vector<float>& ao, const GBuffer& g, float from, float to) {
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < ao.size(); ++i)
    if (std::abs(g.x[i]) >= from && std::abs(g.x[i]) < to) sum += ao[i], ++n;
  EXPECT_GT(n, 20u) << "too few pixels in |x| in [" << from << ", " << to << ")";
  return n ? sum / double(n) : 0;
}

}  // namespace

TEST_F(AoPassTest, ConcaveCreaseIsOccludedConvexEdgeAndFloorAreNot) {
  constexpr float kRadius = 0.5f;
  const scene::FrameState frame = wedgeFrame(kRadius, 0);
  const GBuffer valley = traceWedge(frame, Shape::Valley), ridge = traceWedge(frame, Shape::Ridge),
                floor = traceWedge(frame, Shape::Floor);
  const std::vector<float> valleyAo = run(frame, valley), ridgeAo = run(frame, ridge), floorAo = run(frame, floor);

  // Convex and flat: every sample lies on or below the tangent plane, under the angle bias.
  for (size_t i = 0; i < floorAo.size(); ++i) {
    ASSERT_EQ(floorAo[i], 1.0f) << "floor pixel " << i;
    ASSERT_EQ(ridgeAo[i], 1.0f) << "ridge pixel " << i << " at x " << ridge.x[i];
  }
  // In the valley the other wall rises within the radius near the crease, and only there.
  const double nearCrease = meanAo(valleyAo, valley, 0.0f, 0.25f * kRadius);
  const double halfway = meanAo(valleyAo, valley, 0.25f * kRadius, 0.5f * kRadius);
  std::cout << "  valley AO: " << nearCrease << " within R/4 of the crease, " << halfway << " at R/4..R/2\n";
  EXPECT_LT(nearCrease, 0.8);
  EXPECT_LT(nearCrease, halfway);
  EXPECT_LT(halfway, 1.0);
  for (size_t i = 0; i < valleyAo.size(); ++i) {
    if (std::abs(valley.x[i]) > 1.05f * kRadius) {
      ASSERT_EQ(valleyAo[i], 1.0f) << "beyond the radius, x " << valley.x[i];
    }
  }
}

TEST_F(AoPassTest, RadiusZeroLeavesNoOcclusion) {
  const scene::FrameState frame = wedgeFrame(0.0f, 4);
  const GBuffer valley = traceWedge(frame, Shape::Valley);
  for (float ao : run(frame, valley)) ASSERT_EQ(ao, 1.0f);
}

TEST_F(AoPassTest, BlurSmoothsThePatternButKeepsTheCrease) {
  // The per-pixel rotation leaves a pattern the blur removes: along the valley (constant x),
  // AO varies less after the blur, and the crease stays darker than the walls.
  constexpr float kRadius = 0.5f;
  const GBuffer valley = traceWedge(wedgeFrame(kRadius, 0), Shape::Valley);
  const std::vector<float> raw = run(wedgeFrame(kRadius, 0), valley), blurred = run(wedgeFrame(kRadius, 4), valley);
  // Spread across rows at each column inside the occluded band, averaged over those columns.
  const auto rowSpread = [&](const std::vector<float>& ao) {
    double spread = 0;
    int columns = 0;
    for (int x = 0; x < kSize.x; ++x) {
      const size_t centre = size_t(kSize.y / 2) * size_t(kSize.x) + size_t(x);
      if (std::abs(valley.x[centre]) > 0.4f * kRadius) continue;
      float lo = 1, hi = 0;
      for (int y = 8; y < kSize.y - 8; ++y) {
        const float v = ao[size_t(y) * size_t(kSize.x) + size_t(x)];
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
      spread += hi - lo;
      ++columns;
    }
    return spread / std::max(columns, 1);
  };
  std::cout << "  AO spread along the crease: " << rowSpread(raw) << " raw, " << rowSpread(blurred) << " blurred\n";
  EXPECT_LT(rowSpread(blurred), 0.6 * rowSpread(raw));
  EXPECT_LT(meanAo(blurred, valley, 0.0f, 0.125f * kRadius), meanAo(blurred, valley, 0.375f * kRadius, 0.5f * kRadius));
}

}  // namespace fracaleido::render
