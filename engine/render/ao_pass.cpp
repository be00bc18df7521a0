#include "render/ao_pass.h"

#include "render/passes.h"
#include "shader/codegen.h"

namespace fracaleido::render {

AoPass::AoPass(gpu::Context& context, const shader::ShaderCompiler& compiler, const gpu::Buffer& uniforms,
               const gpu::Image& surface, const gpu::Image& normal, const gpu::Image& ao, const gpu::Image& scratch,
               const gpu::Buffer& hitList, uint32_t hitGroupsPerRow)
    : hbao_(buildPass(context, compiler, shader::generateHbaoShader(), sizeof(abi::PassPush))),
      blur_(buildPass(context, compiler, shader::generateAoBlurShader(), sizeof(abi::BlurPush))),
      hitGroupsPerRow_(hitGroupsPerRow) {
  hbaoBindings_ = bindPass(context, hbao_, uniforms,
                           {{"gSurface", &surface}, {"gNormal", &normal}, {"aoImage", &ao}, {"HIT_LIST", &hitList}});
  blurAcross_ = bindPass(context, blur_, uniforms, {{"aoIn", &ao}, {"aoOut", &scratch}, {"HIT_LIST", &hitList}});
  blurDown_ = bindPass(context, blur_, uniforms, {{"aoIn", &scratch}, {"aoOut", &ao}, {"HIT_LIST", &hitList}});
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
  commands.dispatch(hbao_.pipeline, hbaoBindings_, groups, hbaoPush);
  clock.lap(commands, &GpuPassSeconds::hbao);
  if (!blur) return;
  commands.computeBarrier();
  commands.dispatch(blur_.pipeline, blurAcross_, groups, abi::BlurPush{push.tile, {1, 0, overList, 0}});
  commands.computeBarrier();
  commands.dispatch(blur_.pipeline, blurDown_, groups, abi::BlurPush{push.tile, {0, 1, overList, 0}});
  clock.lap(commands, &GpuPassSeconds::blur);
}

}  // namespace fracaleido::render
