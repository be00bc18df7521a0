// The GPU distance estimator and orbit trap (shaders/distance.glsl with the generated
// operator calls) against the CPU reference (fractal::DistanceEstimator) at random points.
#include "render/distance_probe.h"

#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "fractal/ambient_occlusion.h"
#include "fractal/palette.h"
#include "gpu_test_support.h"
#include "scene/camera.h"

namespace fracaleido::render {
namespace {

using fractal::FractalParams;
using Op = const fractal::OperatorDescriptor*;
using testing::GpuTest;

constexpr float kRelativeTolerance = 1e-4f;
// Near a mirror plane (or a fold's threshold) float32 on the two sides can legitimately branch
// differently, after which the orbits part; such points must stay rare.
constexpr double kRequiredAgreement = 0.999;
constexpr int kPoints = 4096;
// The orbit-trap weights start from theta = acos(q.z), and lavapipe's acos is a polynomial
// approximation good to ~1.6e-4 (Vulkan allows that; its atan is good to ~3e-6): an empty
// stack's weights already differ by up to 7e-5. pointsWithStableTrap() keeps points where the
// stack amplifies an input error at most ~10-fold, hence 10 x 1.6e-4 ~ 2e-3 for random
// parameters. Fixed cases that amplify less (the empty stack, the Devils Hedron) keep 1e-4.
constexpr float kTrapTolerance = 1e-4f;

glm::vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<float> normal;
  glm::vec3 v;
  do v = {normal(rng), normal(rng), normal(rng)};
  while (glm::length(v) < 1e-3f);
  return glm::normalize(v);
}

float uniform(std::mt19937& rng, float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }

// Values in the ranges that make an interesting fractal; an operator without its own line here
// gets values drawn from its parameters' kinds.
fractal::Operator randomOperator(Op kind, std::mt19937& rng) {
  const std::string_view name = kind->name;
  if (name == "plane_fold") return fractal::makeOperator(*kind, {randomUnit(rng), uniform(rng, -0.5f, 0.5f)});
  if (name == "rotation") return fractal::makeOperator(*kind, {randomUnit(rng), uniform(rng, -180, 180)});
  if (name == "box_fold") return fractal::makeOperator(*kind, {uniform(rng, 0.5f, 2.0f)});
  if (name == "sphere_fold") {
    const float minRadius2 = uniform(rng, 0.05f, 0.5f);
    return fractal::makeOperator(*kind, {minRadius2, uniform(rng, minRadius2, 1.5f)});
  }
  fractal::Operator op = fractal::makeOperator(*kind);
  for (size_t i = 0; i < kind->params.size(); ++i) {
    const fractal::ParamSpec& spec = kind->params[i];
    switch (spec.kind) {
      case fractal::ParamKind::Direction:
        op.values[i] = randomUnit(rng);
        break;
      case fractal::ParamKind::Vector:
        op.values[i] = {uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        break;
      case fractal::ParamKind::Angle:
        op.values[i].x = uniform(rng, -180, 180);
        break;
      case fractal::ParamKind::Number:
        op.values[i].x = spec.defaultValue.x * uniform(rng, 0.5f, 1.5f);
        break;
    }
  }
  return op;
}

FractalParams randomParams(const std::vector<Op>& stack, std::mt19937& rng) {
  FractalParams params;
  params.iterations = std::uniform_int_distribution<int>(6, 16)(rng);
  const float magnitude = uniform(rng, 1.5f, 3.0f);
  params.scale = uniform(rng, 0, 1) < 0.2f ? -magnitude : magnitude;
  params.offsetIsPosition = uniform(rng, 0, 1) < 0.25f;
  params.offset = {uniform(rng, -1.5f, 1.5f), uniform(rng, -1.5f, 1.5f), uniform(rng, -1.5f, 1.5f)};
  for (Op kind : stack) params.operators.push_back(randomOperator(kind, rng));
  return params;
}

// Uniform points in [-extent, extent]^3.
std::vector<glm::vec3> randomPoints(std::mt19937& rng, int count, float extent = 2) {
  std::vector<glm::vec3> points(static_cast<size_t>(count));
  for (glm::vec3& p : points)
    p = {uniform(rng, -extent, extent), uniform(rng, -extent, extent), uniform(rng, -extent, extent)};
  return points;
}

// Inside a fractal set the orbit stays bounded and is chaotic: any float32 rounding difference
// grows by |scale| per iteration until it is O(1). The GPU and CPU agree there only because
// they round the same way (rotation.glsl is `precise`, so no fused multiply-adds); uniform
// points test that. Outside the set, where a march evaluates the DE far from the surface, the
// estimate is well conditioned: uniform candidates in [-3, 3]^3, kept where DE >= 0.01.
std::vector<glm::vec3> pointsOutsideTheSet(const fractal::DistanceEstimator& de, std::mt19937& rng) {
  std::vector<glm::vec3> points;
  for (int candidate = 0; candidate < 10 * kPoints && points.size() < size_t{kPoints}; ++candidate) {
    const glm::vec3 p = randomPoints(rng, 1, 3.0f).front();
    if (de(p) >= 0.01f) points.push_back(p);
  }
  return points;
}

// The orbit trap iterates the stack on (phi, theta, r) without the scale step; with sphere
// inversions that orbit can be chaotic too. Points count where the CPU reference is stable:
// three nudges of relative size 1e-5 move its weights by at most 1e-4.
std::vector<glm::vec3> pointsWithStableTrap(const fractal::DistanceEstimator& de, std::mt19937& rng) {
  std::vector<glm::vec3> points;
  for (const glm::vec3& p : randomPoints(rng, kPoints)) {
    const glm::vec3 w = de.orbitTrapWeights(p);
    bool stable = true;
    for (int k = 0; k < 3 && stable; ++k)
      stable = glm::length(de.orbitTrapWeights(p + randomUnit(rng) * (1e-5f * glm::length(p))) - w) <= 1e-4f;
    if (stable) points.push_back(p);
  }
  return points;
}

std::string describe(const FractalParams& params) {
  std::string out;
  for (const auto& op : params.operators) {
    out += std::string(op.name()) + " ";
    if (!op.iterations.all())
      out += "[" + std::to_string(op.iterations.first) + ", " + std::to_string(op.iterations.last) + "] ";
  }
  return out + "scale " + std::to_string(params.scale) + ", " + std::to_string(params.iterations) + " iterations" +
         (params.offsetIsPosition ? ", offset position" : "");
}

std::string at(glm::vec3 p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")";
}

fractal::TrapShapes randomTrapShapes(std::mt19937& rng) {
  return {{uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)}, randomUnit(rng), uniform(rng, -1, 1)};
}

// |gpu - cpu| within relative `tolerance` (absolute below 1).
bool close(float gpu, float cpu, float tolerance) {
  return std::abs(gpu - cpu) <= tolerance * std::max(1.0f, std::abs(cpu));
}

// Hit points of a CPU march of the frame's rays, with the CPU normal and DE slope there: where
// the renderer evaluates DE-based AO.
std::vector<ProbeInput> surfacePoints(const scene::FrameState& frame) {
  const fractal::DistanceEstimator de(frame.fractal);
  const scene::CameraBasis basis = scene::cameraBasis(frame.camera, frame.resolution);
  const float cone = scene::coneFactor(basis, frame.resolution.y, frame.march.detail);
  std::vector<ProbeInput> inputs;
  for (int y = 0; y < frame.resolution.y; ++y)
    for (int x = 0; x < frame.resolution.x; ++x) {
      const glm::vec3 dir = scene::primaryRay(basis, frame.resolution, float(x) + 0.5f, float(y) + 0.5f);
      const fractal::MarchResult r = fractal::march(de, basis.position, dir, {200, frame.march.maxDistance, cone});
      if (!r.hit) continue;
      const glm::vec3 p = basis.position + r.t * dir;
      const float h = fractal::normalStep(r.t, cone);
      inputs.push_back({p, de.normal(p, h), fractal::gradientLength(de, p, h), 0});
    }
  return inputs;
}

}  // namespace

class DistanceProbe : public GpuTest {
 protected:
  // The GPU DE agrees with the CPU DE to relative kRelativeTolerance on kRequiredAgreement of
  // `points`; returns how many points were compared.
  void expectDistanceAgrees(const FractalParams& params, const std::vector<glm::vec3>& points) {
    const std::vector<glm::vec4> gpu = probeDistance(context(), compiler(), params, points);
    ASSERT_EQ(gpu.size(), points.size());
    const fractal::DistanceEstimator de(params);
    size_t agree = 0;
    std::string example;
    for (size_t i = 0; i < points.size(); ++i) {
      const float cpu = de(points[i]);
      if (std::abs(gpu[i].x - cpu) <= kRelativeTolerance * std::abs(cpu))
        ++agree;
      else if (example.empty())
        example = "e.g. at " + at(points[i]) + ": cpu " + std::to_string(cpu) + ", gpu " + std::to_string(gpu[i].x);
    }
    EXPECT_GE(double(agree), kRequiredAgreement * double(points.size())) << describe(params) << "; " << example;
  }

  // The GPU orbit-trap weights (a unit vector) lie within `tolerance` of the CPU's.
  void expectTrapAgrees(const FractalParams& params, const std::vector<glm::vec3>& points, float tolerance) {
    const std::vector<glm::vec4> gpu = probeDistance(context(), compiler(), params, points);
    ASSERT_EQ(gpu.size(), points.size());
    const fractal::DistanceEstimator de(params);
    size_t agree = 0;
    std::string example;
    for (size_t i = 0; i < points.size(); ++i) {
      const glm::vec3 cpu = de.orbitTrapWeights(points[i]);
      const glm::vec3 weights(gpu[i].y, gpu[i].z, gpu[i].w);
      if (glm::length(weights - cpu) <= tolerance)
        ++agree;
      else if (example.empty())
        example = "e.g. at " + at(points[i]) + ": cpu " + at(cpu) + ", gpu " + at(weights);
    }
    EXPECT_GE(double(agree), kRequiredAgreement * double(points.size())) << describe(params) << "; " << example;
  }
};

TEST_F(DistanceProbe, EachOperatorAloneMatchesTheCpuReference) {
  // Alone, each operator's DE is well conditioned everywhere in the box: every point counts.
  std::mt19937 rng(7);
  for (Op kind : fractal::operatorDescriptors()) {
    for (int trial = 0; trial < 3; ++trial) {
      const FractalParams params = randomParams({kind}, rng);
      expectDistanceAgrees(params, randomPoints(rng, kPoints));
      expectTrapAgrees(params, pointsWithStableTrap(fractal::DistanceEstimator(params), rng), kTrapTolerance);
    }
  }
}

TEST_F(DistanceProbe, DevilsHedronMatchesTheCpuReference) {
  std::mt19937 rng(1);
  const std::vector<glm::vec3> points = randomPoints(rng, 4 * kPoints);
  expectDistanceAgrees(testing::devilsHedronParams(), points);
  expectTrapAgrees(testing::devilsHedronParams(), points, kRelativeTolerance);
}

TEST_F(DistanceProbe, RandomStacksMatchTheCpuReference) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> length(2, 6), kind(0, static_cast<int>(fractal::operatorDescriptors().size()) - 1);
  int distanceChecked = 0, trapChecked = 0;
  for (int draw = 0; draw < 40 && (distanceChecked < 10 || trapChecked < 10); ++draw) {
    std::vector<Op> stack(static_cast<size_t>(length(rng)));
    for (Op& k : stack) k = fractal::operatorDescriptors()[static_cast<size_t>(kind(rng))];
    const FractalParams params = randomParams(stack, rng);
    const fractal::DistanceEstimator de(params);
    // A set that fills the whole box leaves nothing well conditioned to compare: draw again.
    if (const auto outside = pointsOutsideTheSet(de, rng); outside.size() >= 1024 && distanceChecked < 10) {
      expectDistanceAgrees(params, outside);
      expectDistanceAgrees(params, randomPoints(rng, kPoints));
      ++distanceChecked;
    }
    if (const auto stable = pointsWithStableTrap(de, rng); stable.size() >= kPoints / 2 && trapChecked < 10) {
      expectTrapAgrees(params, stable, kTrapTolerance);
      ++trapChecked;
    }
  }
  EXPECT_EQ(distanceChecked, 10);
  EXPECT_EQ(trapChecked, 10);
}

// Operators in some iterations only (the generated range tests, fractal::IterationRange) and
// plane folds whose distance the timeline left at 0 (passed as a literal, ParamSpec packedAt),
// in random stacks: the GPU applies each where the CPU does.
TEST_F(DistanceProbe, RangedOperatorsAndLiteralParametersMatchTheCpuReference) {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> length(2, 6), kind(0, static_cast<int>(fractal::operatorDescriptors().size()) - 1);
  int checked = 0, ranged = 0, literal = 0;
  for (int draw = 0; draw < 40 && checked < 10; ++draw) {
    std::vector<Op> stack(static_cast<size_t>(length(rng)));
    for (Op& k : stack) k = fractal::operatorDescriptors()[static_cast<size_t>(kind(rng))];
    FractalParams params = randomParams(stack, rng);
    for (fractal::Operator& op : params.operators) {
      if (uniform(rng, 0, 1) < 0.5f) {
        const int first = std::uniform_int_distribution<int>(0, params.iterations - 1)(rng);
        op.iterations = {first, std::uniform_int_distribution<int>(first, params.iterations + 2)(rng)};
        ++ranged;
      }
      if (op.name() == "plane_fold" && uniform(rng, 0, 1) < 0.5f) {
        op.at("distance").x = 0;
        op.literalParams = 1u << fractal::paramIndex(*op.descriptor, "distance");
        ++literal;
      }
    }
    const fractal::DistanceEstimator de(params);
    if (const auto outside = pointsOutsideTheSet(de, rng); outside.size() >= 1024) {
      expectDistanceAgrees(params, outside);
      expectDistanceAgrees(params, randomPoints(rng, kPoints));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 10);
  EXPECT_GT(ranged, 5);
  EXPECT_GT(literal, 2);
}

TEST_F(DistanceProbe, EmptyStackAndNoPoints) {
  FractalParams params;
  params.iterations = 3;
  const std::vector<glm::vec3> points = {{0.5f, -0.25f, 1.0f}, {0, 0, 0}, {-1.5f, 1.25f, 0.125f}};
  const std::vector<glm::vec4> gpu = probeDistance(context(), compiler(), params, points);
  const fractal::DistanceEstimator de(params);
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(gpu[i].x, de(points[i]), 1e-5f * de(points[i]));
    const glm::vec3 w = de.orbitTrapWeights(points[i]);
    EXPECT_LE(glm::length(glm::vec3(gpu[i].y, gpu[i].z, gpu[i].w) - w), kRelativeTolerance) << at(points[i]);
  }
  EXPECT_TRUE(probeDistance(context(), compiler(), params, {}).empty());
}

}  // namespace fracaleido::render

namespace fracaleido::render {

TEST_F(DistanceProbe, ClassicTrapsMatchTheCpuReference) {
  // The traps ride on the DE's own loop, so they agree wherever the DE does.
  std::mt19937 rng(11);
  std::vector<FractalParams> cases = {testing::devilsHedronParams()};
  for (int i = 0; i < 4; ++i)
    cases.push_back(randomParams({&fractal::operatorNamed("plane_fold"), &fractal::operatorNamed("rotation"),
                                  &fractal::operatorNamed("sphere_fold")},
                                 rng));
  for (const FractalParams& params : cases) {
    scene::FrameState frame;
    frame.fractal = params;
    frame.coloring.traps = randomTrapShapes(rng);
    frame.ao.radius = 0;
    std::vector<ProbeInput> inputs;
    for (const glm::vec3& p : randomPoints(rng, kPoints)) inputs.push_back({.point = p});
    const std::vector<ProbeResult> gpu = probeShading(context(), compiler(), frame, inputs);
    ASSERT_EQ(gpu.size(), inputs.size());
    const fractal::DistanceEstimator de(params);
    size_t agree = 0;
    std::string example;
    for (size_t i = 0; i < inputs.size(); ++i) {
      const fractal::TrapDistances cpu = de.trapDistances(inputs[i].point, frame.coloring.traps);
      const fractal::TrapDistances& g = gpu[i].traps;
      if (close(g.origin, cpu.origin, kRelativeTolerance) && close(g.plane, cpu.plane, kRelativeTolerance) &&
          close(g.point, cpu.point, kRelativeTolerance))
        ++agree;
      else if (example.empty())
        example = "e.g. at " + at(inputs[i].point) + ": cpu " + at({cpu.origin, cpu.plane, cpu.point}) + ", gpu " +
                  at({g.origin, g.plane, g.point});
    }
    EXPECT_GE(double(agree), kRequiredAgreement * double(inputs.size())) << describe(params) << "; " << example;
  }
}

TEST_F(DistanceProbe, DeAmbientOcclusionMatchesTheCpuReference) {
  scene::FrameState frame = testing::frameOf(testing::devilsHedronParams(), {48, 27});
  frame.ao.radius = 0.4f;
  frame.ao.steps = 8;
  frame.ao.strength = 2.0f;
  const std::vector<ProbeInput> inputs = surfacePoints(frame);
  ASSERT_GT(inputs.size(), 100u);
  const std::vector<ProbeResult> gpu = probeShading(context(), compiler(), frame, inputs);
  const fractal::DistanceEstimator de(frame.fractal);
  const fractal::DeAoSettings settings{frame.ao.radius, frame.ao.steps, frame.ao.strength};
  size_t agree = 0, occluded = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const float cpu = fractal::deAmbientOcclusion(de, inputs[i].point, inputs[i].normal, inputs[i].slope, settings);
    agree += std::abs(gpu[i].deAo - cpu) <= 1e-4f;
    occluded += cpu < 0.9f;
  }
  EXPECT_GE(double(agree), kRequiredAgreement * double(inputs.size()));
  EXPECT_GT(occluded, inputs.size() / 20) << "a test without occluded points would prove little";
}

TEST_F(DistanceProbe, PaletteMatchesTheCpuReference) {
  // lavapipe's cos and pow are approximations (Vulkan allows ~1e-4 here): 3e-4 in linear light.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    scene::FrameState frame;
    frame.fractal = testing::devilsHedronParams();
    frame.ao.radius = 0;
    fractal::CosinePalette& palette = frame.coloring.palette;
    for (int c = 0; c < 3; ++c) {
      palette.a[c] = uniform(rng, 0, 1);
      palette.b[c] = uniform(rng, -0.6f, 0.6f);
      palette.c[c] = uniform(rng, 0, 3);
      palette.d[c] = uniform(rng, 0, 1);
    }
    std::vector<ProbeInput> inputs;
    for (int i = 0; i < 1024; ++i) inputs.push_back({.point = {0.3f, 0.2f, 0.1f}, .paletteT = uniform(rng, -4, 4)});
    const std::vector<ProbeResult> gpu = probeShading(context(), compiler(), frame, inputs);
    for (size_t i = 0; i < inputs.size(); ++i) {
      const glm::vec3 cpu = fractal::paletteColor(palette, inputs[i].paletteT);
      ASSERT_LE(glm::length(gpu[i].palette - cpu), 3e-4f)
          << "t " << inputs[i].paletteT << ": cpu " << at(cpu) << ", gpu " << at(gpu[i].palette);
    }
  }
}

}  // namespace fracaleido::render
