// render::bindPass: resources go to a pass's bindings by name, and every mismatch (a binding
// without its resource, a resource the pass has no binding for, the wrong kind or texel
// format) is an InternalError naming the pass and the binding, before Vulkan sees it.
#include <functional>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "gpu_test_support.h"
#include "render/passes.h"
#include "shader/codegen.h"
#include "shaders/shared/frame_abi.h"

namespace fracaleido::render {
namespace {

using testing::GpuTest;

std::string bindError(const std::function<void()>& bind) {
  try {
    bind();
  } catch (const InternalError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST_F(GpuTest, BindPassTakesResourcesByNameAndRefusesEveryMismatch) {
  gpu::Context& context = testing::sharedContext();
  const Pass blur =
      buildPass(context, testing::sharedCompiler(), shader::generateAoBlurShader(), sizeof(abi::BlurPush));
  gpu::Buffer frame = context.createBuffer(sizeof(abi::FrameUniforms), gpu::BufferUsage::UniformAndStorage);
  gpu::Buffer hits = context.createBuffer(64, gpu::BufferUsage::StorageAndIndirect);
  gpu::Image in = context.createImage(4, 4, gpu::ImagePrecision::Float16);
  gpu::Image out = context.createImage(4, 4, gpu::ImagePrecision::Float16);
  gpu::Image wide = context.createImage(4, 4, gpu::ImagePrecision::Float32);

  // In any order of the names.
  EXPECT_NO_THROW(bindPass(context, blur, frame, {{"HIT_LIST", &hits}, {"aoOut", &out}, {"aoIn", &in}}));
  EXPECT_EQ(bindError([&] {
              bindPass(context, blur, frame, {{"aoIn", &in}, {"HIT_LIST", &hits}});
            }),
            "ao_blur.comp: binding 'aoOut' needs exactly one resource of that name");
  EXPECT_EQ(bindError([&] {
              bindPass(context, blur, frame, {{"aoIn", &in}, {"aoOut", &out}, {"aoOut", &in}, {"HIT_LIST", &hits}});
            }),
            "ao_blur.comp: binding 'aoOut' needs exactly one resource of that name");
  EXPECT_EQ(bindError([&] {
              bindPass(context, blur, frame, {{"aoIn", &in}, {"aoOut", &out}, {"HIT_LIST", &hits}, {"gTrap", &wide}});
            }),
            "ao_blur.comp: 4 resources for its 3 bindings (one it does not have?)");
  EXPECT_EQ(bindError([&] {
              bindPass(context, blur, frame, {{"aoIn", &wide}, {"aoOut", &out}, {"HIT_LIST", &hits}});
            }),
            "ao_blur.comp: the resource for 'aoIn' is not of its kind or texel format");
  EXPECT_EQ(bindError([&] {
              bindPass(context, blur, frame, {{"aoIn", &in}, {"aoOut", &out}, {"HIT_LIST", &in}});
            }),
            "ao_blur.comp: the resource for 'HIT_LIST' is not of its kind or texel format");
}

}  // namespace
}  // namespace fracaleido::render
