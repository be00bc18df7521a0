#pragma once
// FrameState -> abi::FrameUniforms, the data every pass reads: the ONE place that packs it,
// so the march, shade and probe shaders always see the same numbers. Internal to
// engine/render (it includes the C++/GLSL interface header, shaders/shared/frame_abi.h).
#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "scene/frame_state.h"
#include "shaders/shared/frame_abi.h"

namespace fracaleido::render {

// At most FRAC_MAX_OPERATORS operators (InternalError otherwise: the timeline rejects more).
// march.maxDistance <= 0 means `auto`: |camera position| + 25, the original's choice.
// `lensPoint`: the anti-aliasing sample's point of the unit lens disk (scene::throughLens), for
// a frame with an aperture; without, the pinhole.
abi::FrameUniforms packFrameUniforms(const scene::FrameState& frame, std::optional<glm::vec2> lensPoint = {});

// The operator kinds of `params`, in order: the stack a shader must be generated for.
fractal::OperatorStack operatorStack(const fractal::FractalParams& params);

}  // namespace fracaleido::render
