#pragma once
// The camera as the matrices other tools read (docs/export.md). All are glm matrices for column
// vectors (p' = M p); glm's memory order of such a matrix is the row-major order of the same
// matrix for row vectors (p' = p M), which is what OpenEXR's m44f (Imath) and USD's matrix4d
// store, so their 16 numbers are written in glm's order as they are.
#include <glm/mat4x4.hpp>

#include "scene/camera.h"

namespace fracaleido::scene {

// The camera's frame in the convention of OpenGL, glTF, USD, Blender and Nuke: the camera
// looks down its local -Z, +Y is up in the image, +X right, the origin at its position. Its
// columns are right, up, -forward and position. Roll is in `up` and `right` already; a lens
// sample's shear is not (the pinhole's camera).
glm::mat4 cameraToWorld(const CameraBasis& basis);

// OpenEXR's worldToCamera: its camera space is RenderMan's, left-handed: x right, y up, z along
// the view axis (a point in front of the camera has z > 0, its depth as our Z AOV has it).
glm::mat4 exrWorldToCamera(const CameraBasis& basis);

// OpenEXR's worldToNDC: (0, 0) is the top-left corner of the image, (1, 1) the bottom-right,
// x right and y down, after the division by w that a projective matrix needs (Imath's
// multVecMatrix divides). The third coordinate after the division is 1 / depth (so the matrix
// is invertible and keeps the depth); OpenEXR says to discard it.
glm::mat4 exrWorldToNdc(const CameraBasis& basis);

}  // namespace fracaleido::scene
