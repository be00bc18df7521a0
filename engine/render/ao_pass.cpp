#include "render/ao_pass.h"

#include "render/passes.h"
#include "shader/codegen.h"

namespace fracaleido::render {

AoPass::AoPass(gpu::Context& context, const shader::ShaderCompiler& compiler, const gpu::Buffer& uniforms,
               const gpu::Image& surface, const gpu::Image& normal, const gpu::Image& ao, const gpu::Image& scratch)
    : hbao_(buildPipeline(context, compiler, shader::expandTemplate("hbao.comp", {}), 3, sizeof(abi::PassPush))),
      blur_(buildPipeline(context, compiler, shader::expandTemplate("ao_blur.comp", {}), 2, sizeof(abi::BlurPush))) {
  hbaoBindings_ = context.createBindGroup(hbao_, passResources(uniforms, {&surface, &normal, &ao}));
  blurAcross_ = context.createBindGroup(blur_, passResources(uniforms, {&ao, &scratch}));
  blurDown_ = context.createBindGroup(blur_, passResources(uniforms, {&scratch, &ao}));
}

void AoPass::record(gpu::Commands& commands, const abi::PassPush& push, bool blur, PassClock& clock) const {
  const gpu::WorkGroups groups = groupsFor(push.tile);
  commands.dispatch(hbao_, hbaoBindings_, groups, push);
  clock.lap(commands, &GpuPassSeconds::hbao);
  if (!blur) return;
  commands.computeBarrier();
  commands.dispatch(blur_, blurAcross_, groups, abi::BlurPush{push.tile, {1, 0, 0, 0}});
  commands.computeBarrier();
  commands.dispatch(blur_, blurDown_, groups, abi::BlurPush{push.tile, {0, 1, 0, 0}});
  clock.lap(commands, &GpuPassSeconds::blur);
}

}  // namespace fracaleido::render
