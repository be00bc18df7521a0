#pragma once
// Values that may be keyframe tracks: each reader takes a plain value (with the messages of
// yaml_reader.h) or a map with `keys` (docs/timeline-format.md, "Tracks"):
//
//   fov:
//     interpolation: catmull_rom     # default of the keys (else linear; catmull_rom for points)
//     ease: in_out_sine              # default ease of the keys (else none)
//     extrapolate: hold              # hold | linear | loop
//     space: log                     # numbers and vectors: interpolate log(value)
//     keys:
//       - {time: 0s, value: 60, ease: in_out_cubic}
//       - {frame: 48, value: 40, interpolation: bezier, handles: {in: [-0.5, 0], out: [0.5, 0]}}
//
// Every key value is read and checked like a plain value ("camera.fov.keys[1].value"); the
// evaluated values are checked against the same rule at every time (Track::at). Internal to
// engine/timeline.
#include <optional>

#include <glm/vec3.hpp>

#include "timeline/timeline.h"
#include "timeline/yaml_reader.h"

namespace fracaleido::timeline::detail {

// A number that keeps `rule` ("must be greater than 0").
Param<float> readNumberParam(const Field& field, ValueRule rule);
// camera.fov: 0 < fov < 180 degrees, a track interpolates log(tan(fov/2)).
Param<float> readFovParam(const Field& field);
// An integer in min..max; a track is rounded to the nearest integer at every time.
Param<int> readIntegerParam(const Field& field, int min, int max);
// [x, y, z]; `point` tracks (camera.position, camera.look_at) use centripetal catmull_rom,
// their default interpolation.
Param<glm::vec3> readVectorParam(const Field& field, bool point = false);
// [x, y, z], never [0, 0, 0] (camera.up), kept as written.
Param<glm::vec3> readNonZeroVectorParam(const Field& field);
// A direction: non-zero, normalised; a track turns on the unit sphere.
Param<glm::vec3> readDirectionParam(const Field& field);
// [r, g, b] in 0..1, sRGB as authored.
Param<glm::vec3> readColorParam(const Field& field);

// camera.path: {speed: keys | constant, ease: ...}.
struct CameraPath {
  std::optional<PathTiming> constantSpeed;  // nullopt: the camera keeps the key times
  FileLoc loc;
};
CameraPath readCameraPath(const Field& field);
// Re-times the camera.position track by arc length. A constant speed needs a position track
// with at least two keys: fails at the path otherwise.
void applyCameraPath(Param<glm::vec3>& position, const CameraPath& path);

// output.fps as written when it is a valid frame rate, else the default: what `frame:` key
// times are converted with. Errors in output.fps itself are reported where it is read.
ReadContext peekReadContext(const YAML::Node& root);

}  // namespace fracaleido::timeline::detail
