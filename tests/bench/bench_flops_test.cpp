// The FLOP table of tools/bench/harness/flop_table.h against the compiled code: each
// operator's GLSL function, walked in the SPIR-V glslang makes of it, must add up to the
// table's all-arms count, so editing an operator without the table fails here.
#include <gtest/gtest.h>

#include <vector>

#include "core/errors.h"
#include "flop_table.h"
#include "shader/codegen.h"
#include "shader/compiler.h"

namespace fracaleido::bench {
namespace {

// Every operator's descriptor counts what its compiled GLSL function does.
TEST(BenchFlops, DescriptorsMatchTheCompiledOperatorFunctions) {
  const fractal::OperatorStack stack(fractal::operatorDescriptors().begin(), fractal::operatorDescriptors().end());
  const shader::ShaderCompiler compiler(std::nullopt);
  const shader::CompiledShader probe = compiler.compile(shader::generateDistanceProbeShader(stack));
  for (const fractal::OperatorDescriptor* op : stack) {
    const std::string name(op->name);
    EXPECT_EQ(spirvFunctionFlops(probe.spirv, name), op->flops.allArms) << name;
    EXPECT_LE(op->flops.executed, op->flops.allArms) << name;
  }
  EXPECT_EQ(spirvFunctionFlops(probe.spirv, "no_such_function"), -1);
}

TEST(BenchFlops, DevilsHedronDistanceEstimate) {
  fractal::FractalParams params;
  params.iterations = 12;
  const fractal::Operator fold = fractal::makeOperator("plane_fold");
  params.operators = {fold, fold, fold, fractal::makeOperator("sphere_fold")};
  // 12 x (3 x 13 + 10 + 8) + 7: the folds read their distance
  EXPECT_DOUBLE_EQ(flopsPerDistanceEstimate(params), 691.0);
  // 12 x (3 x 12 + 10 + 8) + 7: a timeline that leaves the distance at 0 (a literal, folded away)
  for (int k = 0; k < 3; ++k) params.operators[static_cast<size_t>(k)].literalParams = 1u << 1;
  EXPECT_DOUBLE_EQ(flopsPerDistanceEstimate(params), 655.0);
  // The sphere fold in iterations 2..5 only: 8 of the 12 iterations lose its 10.
  params.operators[3].iterations = {2, 5};
  EXPECT_DOUBLE_EQ(flopsPerDistanceEstimate(params), 655.0 - 8 * 10);
}

TEST(BenchFlops, RejectsWhatIsNotSpirv) {
  const std::vector<uint32_t> words = {1, 2, 3, 4, 5, 6};
  EXPECT_THROW(spirvFunctionFlops(words, "plane_fold"), InternalError);
}

}  // namespace
}  // namespace fracaleido::bench
