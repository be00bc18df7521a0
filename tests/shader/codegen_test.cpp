#include "shader/codegen.h"

#include <set>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "shader/compiler.h"

namespace fracaleido::shader {
namespace {

using Op = fractal::StackEntry;

const fractal::OperatorDescriptor* const kPlaneFold = &fractal::operatorNamed("plane_fold");
const fractal::OperatorDescriptor* const kRotation = &fractal::operatorNamed("rotation");
const fractal::OperatorDescriptor* const kBoxFold = &fractal::operatorNamed("box_fold");
const fractal::OperatorDescriptor* const kSphereFold = &fractal::operatorNamed("sphere_fold");
const Op kDevilsHedron[] = {kPlaneFold, kPlaneFold, kPlaneFold, kSphereFold};

size_t countOf(const std::string& text, const std::string& needle) {
  size_t count = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++count;
  return count;
}

}  // namespace

TEST(Codegen, OperatorCallsNameEachOperatorsUniformSlots) {
  const Op stack[] = {kPlaneFold, kRotation};
  EXPECT_EQ(operatorCalls(stack),
            "plane_fold(p, dr, u.operatorData[0], u.operatorData[1], u.operatorData[2]);\n"
            "rotation(p, dr, u.operatorData[3], u.operatorData[4], u.operatorData[5]);\n");
  EXPECT_EQ(operatorCalls({}), "// (no operators)\n");
}

TEST(Codegen, RangedOperatorsTestTheIterationAndLiteralParametersAreWrittenIn) {
  // The rotation in some iterations only; the fold's distance (parameter 1, d0.w) a literal 0.
  const Op stack[] = {{kPlaneFold, false, 1u << 1}, {kRotation, true}};
  EXPECT_EQ(operatorCalls(stack),
            "plane_fold(p, dr, vec4(u.operatorData[0].x, u.operatorData[0].y, u.operatorData[0].z, 0.00000000), "
            "u.operatorData[1], u.operatorData[2]);\n"
            "if (i >= u.operatorIterations[1].x && i <= u.operatorIterations[1].y) "
            "rotation(p, dr, u.operatorData[3], u.operatorData[4], u.operatorData[5]);\n");
  // A literal bit on a parameter without packedAt changes nothing.
  const Op rotation[] = {{kRotation, false, 1u}};
  EXPECT_EQ(operatorCalls(rotation), "rotation(p, dr, u.operatorData[0], u.operatorData[1], u.operatorData[2]);\n");
}

TEST(Codegen, MarchShaderHoldsEachUsedOperatorOnceAndCallsTheStackInOrder) {
  const ShaderSource source = generateMarchShader(kDevilsHedron);
  EXPECT_EQ(source.name, "march.comp");
  EXPECT_TRUE(source.text.starts_with("#version 450\n"));
  EXPECT_EQ(countOf(source.text, "void plane_fold("), 1u);
  EXPECT_EQ(countOf(source.text, "void sphere_fold("), 1u);
  EXPECT_EQ(countOf(source.text, "void rotation("), 0u);
  EXPECT_EQ(countOf(source.text, "void box_fold("), 0u);
  // Once in the distance estimator's step and once in the orbit trap's: every chain of either
  // is a loop of that one step.
  EXPECT_EQ(countOf(source.text, "sphere_fold(p, dr, u.operatorData[9], u.operatorData[10], u.operatorData[11]);"), 2u);
  const size_t first = source.text.find("plane_fold(p, dr, u.operatorData[0]");
  const size_t last = source.text.find("sphere_fold(p, dr, u.operatorData[9]");
  ASSERT_NE(first, std::string::npos);
  EXPECT_LT(first, last);
  EXPECT_EQ(source.text.find("//@"), std::string::npos) << "a directive was left unexpanded";
}

// The estimator in 2, 4 and 8 chains and the orbit trap in 2 and 4 are generated: each point
// one call of the step a loop turn, its own variables, and the results in chain order.
TEST(Codegen, DistanceChainsStepEachPointOnceATurn) {
  const std::string chains = distanceChains();
  const auto body = [&](const std::string& signature) {
    const size_t start = chains.find(signature);
    EXPECT_NE(start, std::string::npos) << signature;
    return chains.substr(start, chains.find("\n}\n", start) - start);
  };
  const std::string pair = body("vec2 distanceEstimatePair(vec3 pA, vec3 pB) {");
  EXPECT_EQ(countOf(pair, "distanceEstimateStep("), 2u);
  EXPECT_NE(pair.find("distanceEstimateStep(pB, drB, offsetB, scale, absScale, i);"), std::string::npos);
  EXPECT_NE(pair.find("return vec2(length(pA) / abs(drA), length(pB) / abs(drB));"), std::string::npos);
  EXPECT_EQ(countOf(body("vec4 distanceEstimateQuad(vec3 pA, vec3 pB, vec3 pC, vec3 pD) {"), "distanceEstimateStep("),
            4u);
  const std::string oct = body(
      "vec4 distanceEstimateOct(vec3 pA, vec3 pB, vec3 pC, vec3 pD, vec3 pE, vec3 pF, vec3 pG, vec3 pH, out vec4 "
      "second) {");
  EXPECT_EQ(countOf(oct, "distanceEstimateStep("), 8u);
  EXPECT_NE(oct.find("second = vec4(length(pE) / abs(drE), length(pF) / abs(drF), length(pG) / abs(drG), "
                     "length(pH) / abs(drH));"),
            std::string::npos);
  const std::string traps = body(
      "void orbitTrapWeightsQuad(vec3 hitA, vec3 hitB, vec3 hitC, vec3 hitD, out vec3 weightsA, out vec3 weightsB, "
      "out vec3 weightsC, out vec3 weightsD) {");
  EXPECT_EQ(countOf(traps, "orbitTrapStep("), 4u);
  EXPECT_NE(traps.find("weightsD = orbitTrapWeightsOf(hitD, pD);"), std::string::npos);
  EXPECT_EQ(countOf(body("void orbitTrapWeightsPair("), "orbitTrapStep("), 2u);
}

TEST(Codegen, IncludesCarryLineDirectivesNamingTheTemplateFiles) {
  const ShaderSource source = generateMarchShader(kDevilsHedron);
  EXPECT_NE(source.text.find("#line 1 \"shared/frame_abi.h\"\n"), std::string::npos);
  EXPECT_NE(source.text.find("#line 1 \"distance.glsl\"\n"), std::string::npos);
  EXPECT_NE(source.text.find("#line 1 \"fractal/plane_fold.glsl\"\n"), std::string::npos);
  EXPECT_NE(source.text.find("#line 1 \"generated OPERATOR_CALLS\"\n"), std::string::npos);
  EXPECT_NE(source.text.find("#line 3 \"march.comp\"\n"), std::string::npos);
}

TEST(Codegen, TextDependsOnlyOnTheOperatorStack) {
  EXPECT_EQ(generateMarchShader(kDevilsHedron).text, generateMarchShader(kDevilsHedron).text);
  const Op other[] = {kSphereFold, kPlaneFold};
  EXPECT_NE(generateMarchShader(kDevilsHedron).text, generateMarchShader(other).text);
}

TEST(Codegen, UnknownTemplatesAndUnusedInjectionsAreInternalErrors) {
  EXPECT_THROW(expandTemplate("nope.comp", {}), InternalError);
  const Injection stray[] = {{"NOT_A_MARKER", "x"}};
  EXPECT_THROW(expandTemplate("hbao.comp", stray), InternalError);
  // march.comp needs its injections.
  EXPECT_THROW(expandTemplate("march.comp", {}), InternalError);
}

// Every generated shader must compile: a GLSL error reaching a user would be a bug.
TEST(Codegen, EveryOperatorAndTemplateCompilesToSpirv) {
  const ShaderCompiler compiler(std::nullopt);
  for (Op kind : fractal::operatorDescriptors()) {
    const Op stack[] = {kind};
    for (const ShaderSource& source : {generateMarchShader(stack), generateDistanceProbeShader(stack)}) {
      const CompiledShader compiled = compiler.compile(source);
      ASSERT_FALSE(compiled.spirv.empty()) << source.name;
      EXPECT_EQ(compiled.spirv[0], 0x07230203u);
    }
  }
  EXPECT_EQ(compiler.compile(generateShadeShader()).spirv.at(0), 0x07230203u);
  EXPECT_EQ(compiler.compile(generateShadeShader(false)).spirv.at(0), 0x07230203u);
  EXPECT_NE(generateShadeShader(true).text, generateShadeShader(false).text);  // two SPIR-V cache entries
  const Op mixed[] = {kBoxFold, kSphereFold, kRotation, kPlaneFold, kBoxFold};
  EXPECT_FALSE(compiler.compile(generateMarchShader(mixed)).spirv.empty());
  EXPECT_FALSE(compiler.compile(generateMarchShader(mixed, {.raysPerInvocation = 4})).spirv.empty());
}

// The surface pass compiles the colouring and the DE AO in: a text per combination, each compiles;
// a colouring the ABI does not name is a wiring bug.
TEST(Codegen, SurfaceShaderPerColouringAndAo) {
  const ShaderCompiler compiler(std::nullopt);
  std::set<std::string> texts;
  for (int chains : {4, 8})
    for (int coloring = FRAC_COLORING_SOLID; coloring <= FRAC_COLORING_POINT_TRAP; ++coloring)
      for (bool deAo : {false, true}) {
        const ShaderSource source = generateSurfaceShader(kDevilsHedron, chains, coloring, deAo);
        EXPECT_NE(source.text.find("#define FRAC_SURFACE_COLORING " + std::to_string(coloring)), std::string::npos);
        EXPECT_FALSE(compiler.compile(source).spirv.empty()) << chains << " " << coloring << " " << deAo;
        texts.insert(source.text);
      }
  EXPECT_EQ(texts.size(), 20u);
  EXPECT_THROW(generateSurfaceShader(kDevilsHedron, 6), InternalError);
  EXPECT_EQ(generateSurfaceShader(kDevilsHedron, 4).text,
            generateSurfaceShader(kDevilsHedron, 4, FRAC_COLORING_ORBIT_TRAP, false).text);
  EXPECT_THROW(generateSurfaceShader(kDevilsHedron, 4, FRAC_COLORING_POINT_TRAP + 1, false), InternalError);
  EXPECT_THROW(generateSurfaceShader(kDevilsHedron, 4, -1, false), InternalError);
}

// march.comp in fours (CPU devices) is its own text, and so its own SPIR-V cache entry; other
// counts are a wiring bug.
TEST(Codegen, MarchShaderTakesTwoOrFourRaysPerInvocation) {
  const std::string pairs = generateMarchShader(kDevilsHedron).text;
  const std::string fours = generateMarchShader(kDevilsHedron, {.raysPerInvocation = 4}).text;
  EXPECT_NE(pairs.find("#define FRAC_MARCH_RAYS 2"), std::string::npos);
  EXPECT_NE(fours.find("#define FRAC_MARCH_RAYS 4"), std::string::npos);
  EXPECT_EQ(generateMarchShader(kDevilsHedron, {.raysPerInvocation = 2}).text, pairs);
  EXPECT_THROW(generateMarchShader(kDevilsHedron, {.raysPerInvocation = 3}), InternalError);
  EXPECT_THROW(generateMarchShader(kDevilsHedron, {.raysPerInvocation = 1}), InternalError);
}

// The march in parts (render::marchesInParts): two more texts (the first part, the rest parts),
// both compile; only in eights (and eight rays compile as one march too).
TEST(Codegen, MarchShaderComesInPartsWithEightRays) {
  const MarchShaderChoices wholeChoices{.raysPerInvocation = 8};
  const MarchShaderChoices firstChoices{.raysPerInvocation = 8, .part = MarchPart::First};
  const MarchShaderChoices restChoices{.raysPerInvocation = 8, .part = MarchPart::Rest};
  MarchShaderChoices earlyChoices = firstChoices, earlyRestChoices = restChoices;
  earlyChoices.endRowsEarly = earlyRestChoices.endRowsEarly = true;
  const std::string whole = generateMarchShader(kDevilsHedron, wholeChoices).text;
  const std::string first = generateMarchShader(kDevilsHedron, firstChoices).text;
  const std::string rest = generateMarchShader(kDevilsHedron, restChoices).text;
  EXPECT_NE(whole.find("#define FRAC_MARCH_PHASE 0"), std::string::npos);
  EXPECT_NE(first.find("#define FRAC_MARCH_PHASE 1"), std::string::npos);
  EXPECT_NE(rest.find("#define FRAC_MARCH_PHASE 2"), std::string::npos);
  // Rows that end the first part early: that part only (the rest parts read the rounds back).
  const std::string early = generateMarchShader(kDevilsHedron, earlyChoices).text;
  EXPECT_NE(early.find("#define FRAC_MARCH_EARLY 1"), std::string::npos);
  EXPECT_NE(first.find("#define FRAC_MARCH_EARLY 0"), std::string::npos);
  EXPECT_EQ(generateMarchShader(kDevilsHedron, earlyRestChoices).text, rest);
  const ShaderCompiler compiler(std::nullopt);
  for (const MarchShaderChoices& choices : {firstChoices, earlyChoices, restChoices, wholeChoices})
    EXPECT_FALSE(compiler.compile(generateMarchShader(kDevilsHedron, choices)).spirv.empty());
  // List slots a SIMD row at a time: every part, each compiles.
  EXPECT_NE(first.find("#define FRAC_SUBGROUP_APPEND 0"), std::string::npos);
  for (const MarchPart part : {MarchPart::Whole, MarchPart::First, MarchPart::Rest}) {
    const MarchShaderChoices choices{
        .raysPerInvocation = 8, .part = part, .endRowsEarly = part == MarchPart::First, .subgroupAppends = true};
    const ShaderSource rows = generateMarchShader(kDevilsHedron, choices);
    EXPECT_NE(rows.text.find("#define FRAC_SUBGROUP_APPEND 1"), std::string::npos);
    EXPECT_FALSE(compiler.compile(rows).spirv.empty());
  }
  const MarchShaderChoices pairsInRows{.raysPerInvocation = 2, .subgroupAppends = true};
  EXPECT_FALSE(compiler.compile(generateMarchShader(kDevilsHedron, pairsInRows)).spirv.empty());
  EXPECT_NE(whole.find("#define FRAC_MARCH_RAYS 8"), std::string::npos);
  for (int rays : {2, 4})
    for (const MarchPart part : {MarchPart::First, MarchPart::Rest})
      EXPECT_THROW(generateMarchShader(kDevilsHedron, {.raysPerInvocation = rays, .part = part}), InternalError)
          << rays;
}

// Without the steps AOV the march's misses write no texel (march.comp writeSurface): a text of
// its own for every part and ray count, each compiles; the default writes them.
TEST(Codegen, MarchShaderWithoutTheStepsAovWritesNoMissTexels) {
  const ShaderCompiler compiler(std::nullopt);
  EXPECT_NE(generateMarchShader(kDevilsHedron).text.find("#define FRAC_STEPS_AOV 1\n"), std::string::npos);
  const MarchShaderChoices variants[] = {{.raysPerInvocation = 2},
                                         {.raysPerInvocation = 4},
                                         {.raysPerInvocation = 8, .part = MarchPart::First},
                                         {.raysPerInvocation = 8, .part = MarchPart::Rest}};
  for (MarchShaderChoices choices : variants) {
    const std::string with = generateMarchShader(kDevilsHedron, choices).text;
    choices.stepsAov = false;
    const ShaderSource without = generateMarchShader(kDevilsHedron, choices);
    EXPECT_NE(without.text.find("#define FRAC_STEPS_AOV 0\n"), std::string::npos) << choices.raysPerInvocation;
    EXPECT_NE(without.text, with);
    EXPECT_FALSE(compiler.compile(without).spirv.empty()) << choices.raysPerInvocation;
  }
}

// The cone pass marches two or eight cones an invocation (render::coneChainsFor); both compile.
TEST(Codegen, ConeShaderInPairsOrEights) {
  const ShaderCompiler compiler(std::nullopt);
  for (const int chains : {2, 8}) {
    const ShaderSource source = generateMarchConeShader(kDevilsHedron, true, chains);
    EXPECT_NE(source.text.find("#define FRAC_CONE_CHAINS " + std::to_string(chains) + "\n"), std::string::npos);
    EXPECT_FALSE(compiler.compile(source).spirv.empty()) << chains;
  }
  EXPECT_THROW(generateMarchConeShader(kDevilsHedron, true, 4), InternalError);
}

}  // namespace fracaleido::shader
