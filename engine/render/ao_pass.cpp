#include "render/ao_pass.h"

#include "render/passes.h"
#include "shader/codegen.h"

namespace fracaleido::render {

AoPass::AoPass(gpu::Context& context, const shader::ShaderCompiler& compiler, const gpu::Buffer& uniforms,
               const gpu::Image& surface, const gpu::Image& normal, const gpu::Image& ao, const gpu::Image& scratch,
               const gpu::Buffer& hitList, uint32_t hitGroupsPerRow)
    : hbao_(buildPipeline(context, compiler, shader::expandTemplate("hbao.comp", {}), 3, sizeof(abi::PassPush), 1)),
      blur_(buildPipeline(context, compiler, shader::expandTemplate("ao_blur.comp", {}), 2, sizeof(abi::BlurPush), 1)),
      hitGroupsPerRow_(hitGroupsPerRow) {
  hbaoBindings_ = context.createBindGroup(hbao_, passResources(uniforms, {&surface, &normal, &ao}, {&hitList}));
  blurAcross_ = context.createBindGroup(blur_, passResources(uniforms, {&ao, &scratch}, {&hitList}));
  blurDown_ = context.createBindGroup(blur_, passResources(uniforms, {&scratch, &ao}, {&hitList}));
}

void AoPass::record(gpu::Commands& commands, const abi::PassPush& push, bool blur, PassClock& clock,
                    std::optional<uint32_t> listedHits) const {
  // No hits, nothing to occlude: every texel is the miss's the renderer cleared them to.
  if (listedHits == 0u) {
    clock.lap(commands, &GpuPassSeconds::hbao);
    if (blur) clock.lap(commands, &GpuPassSeconds::blur);
    return;
  }
  const gpu::WorkGroups groups = listedHits ? hitGroupsFor(*listedHits, hitGroupsPerRow_) : groupsFor(push.tile);
  const int overList = listedHits ? 1 : 0;
  abi::PassPush hbaoPush = push;
  hbaoPush.modes.y = overList;
  commands.dispatch(hbao_, hbaoBindings_, groups, hbaoPush);
  clock.lap(commands, &GpuPassSeconds::hbao);
  if (!blur) return;
  commands.computeBarrier();
  commands.dispatch(blur_, blurAcross_, groups, abi::BlurPush{push.tile, {1, 0, overList, 0}});
  commands.computeBarrier();
  commands.dispatch(blur_, blurDown_, groups, abi::BlurPush{push.tile, {0, 1, overList, 0}});
  clock.lap(commands, &GpuPassSeconds::blur);
}

}  // namespace fracaleido::render
