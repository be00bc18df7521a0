#pragma once
// HBAO and its separable cross-bilateral blur over one sample's G-buffer (shaders/hbao.comp,
// shaders/ao_blur.comp; image layouts in shaders/gbuffer.glsl). Internal to engine/render:
// the frame renderer records it between march and shade, and tests drive it directly on
// G-buffers of known geometry.
#include <optional>

#include "gpu/context.h"
#include "render/pass_clock.h"
#include "render/passes.h"
#include "shader/compiler.h"
#include "shaders/shared/frame_abi.h"

namespace fracaleido::render {

class AoPass {
 public:
  // Compiles both shaders. `uniforms` holds abi::FrameUniforms; `surface` and `normal` are the
  // G-buffer; `ao` receives the result; `scratch` (the same size) holds the blur's halfway
  // image; `hitList` is the march's (shaders/hit_list.glsl). All of them must outlive the pass.
  // `hitGroupsPerRow`: render::hitGroupsFor's row over the hit list.
  AoPass(gpu::Context& context, const shader::ShaderCompiler& compiler, const gpu::Buffer& uniforms,
         const gpu::Image& surface, const gpu::Image& normal, const gpu::Image& ao, const gpu::Image& scratch,
         const gpu::Buffer& hitList, uint32_t hitGroupsPerRow);

  // HBAO, then the blur (horizontal, vertical) when `blur`: over the `listedHits` hits of the
  // hit list when given (the march wrote the misses' texels of `ao` and `scratch`), else over
  // every pixel of push.tile. Record a computeBarrier before it (the G-buffer's writes) and
  // after it (the readers of `ao`).
  void record(gpu::Commands& commands, const abi::PassPush& push, bool blur, PassClock& clock,
              std::optional<uint32_t> listedHits) const;

  static constexpr int kShaders = 2;

 private:
  Pass hbao_, blur_;
  gpu::BindGroup hbaoBindings_, blurAcross_, blurDown_;
  uint32_t hitGroupsPerRow_;
};

}  // namespace fracaleido::render
