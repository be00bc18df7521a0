#pragma once
// The camera file writers, one per format; each writes atomically (output/atomic_file.h) and
// throws Failure on I/O errors. Conventions and how to import them: docs/export.md.
#include <filesystem>

#include "export/camera_track.h"

namespace fracaleido::exporting {

// glTF 2.0 binary (.glb) or JSON (.gltf, buffers embedded): one perspective camera on a node
// whose translation and rotation are animated (LINEAR samplers, time = frame / fps), in glTF's
// Y-up world (toYUp). glTF cannot animate a camera's field of view: the first sample's is
// written (the export job warns when it changes).
void writeGltfCamera(const std::filesystem::path& path, const CameraTrack& track);

// Nuke .chan: a line per frame, `frame tx ty tz rx ry rz vfov`, translation in the Y-up world
// (toYUp), rotations in degrees in order ZXY (eulerZxyDegrees), the vertical field of view in
// degrees. The format has no header: nothing but the numbers.
void writeChanCamera(const std::filesystem::path& path, const CameraTrack& track);

// USD ASCII (.usda): a Camera prim with a time sample per frame (time code = frame number) of
// its transform, focal length, fStop and focus distance, in our world as it is, with upAxis
// and metersPerUnit = 1 in the layer's metadata.
void writeUsdCamera(const std::filesystem::path& path, const CameraTrack& track);

}  // namespace fracaleido::exporting
