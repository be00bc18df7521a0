#pragma once
// The camera that every EXR frame carries (output::CameraMetadata), from a frame's state.
#include "output/image_writer.h"
#include "scene/frame_state.h"

namespace fracaleido::job {

// The pinhole camera at the frame's own time (under a shutter, its middle), as the timeline
// resolved it: focus_distance `auto` and camera.focus are numbers here.
output::CameraMetadata cameraMetadata(const scene::FrameState& state);

}  // namespace fracaleido::job
