// The camera as glTF 2.0, through tinygltf (Debian's libtinygltf-dev).
#include <tiny_gltf.h>

#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include "core/errors.h"
#include "core/utf8.h"
#include "export/camera_files.h"
#include "export/gltf_file.h"

namespace fracaleido::exporting {
namespace {

// Appends `count` values of `components` floats as a buffer view and an accessor; returns the accessor.
int addFloats(tinygltf::Model& model, const std::vector<float>& values, int components, int type) {
  std::vector<unsigned char>& bytes = model.buffers[0].data;
  while (bytes.size() % 4 != 0) bytes.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bytes.size();
  view.byteLength = values.size() * sizeof(float);
  const size_t offset = bytes.size();
  bytes.resize(offset + view.byteLength);
  std::memcpy(bytes.data() + offset, values.data(), view.byteLength);
  model.bufferViews.push_back(view);

  tinygltf::Accessor accessor;
  accessor.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.count = values.size() / static_cast<size_t>(components);
  accessor.type = type;
  // Required for an animation's input; written for every accessor.
  accessor.minValues.assign(static_cast<size_t>(components), std::numeric_limits<double>::infinity());
  accessor.maxValues.assign(static_cast<size_t>(components), -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < values.size(); ++i) {
    double& low = accessor.minValues[i % static_cast<size_t>(components)];
    double& high = accessor.maxValues[i % static_cast<size_t>(components)];
    low = std::min(low, static_cast<double>(values[i]));
    high = std::max(high, static_cast<double>(values[i]));
  }
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

tinygltf::Value text(const std::string& s) { return tinygltf::Value(s); }

}  // namespace

void writeGltfCamera(const std::filesystem::path& path, const CameraTrack& track) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = validUtf8(track.toolVersion);
  tinygltf::Value::Object extras;
  extras["timeline"] = text(validUtf8(track.timelinePath));
  extras["timelineHash"] = text(track.timelineHash);
  extras["fps"] = tinygltf::Value(track.fps);
  extras["firstFrame"] = tinygltf::Value(track.samples.front().frame);
  model.asset.extras = tinygltf::Value(extras);
  model.buffers.resize(1);

  const glm::mat4 yUp = toYUp(track.up);
  std::vector<float> times, translations, rotations;
  glm::quat previous(1, 0, 0, 0);
  for (const CameraSample& sample : track.samples) {
    const glm::mat4 m = yUp * sample.cameraToWorld;
    glm::quat q = glm::quat_cast(glm::mat3(m));
    if (glm::dot(q, previous) < 0) q = -q;  // the short way round: LINEAR rotation is a slerp
    previous = q;
    times.push_back(static_cast<float>(sample.frame / track.fps));
    translations.insert(translations.end(), {m[3].x, m[3].y, m[3].z});
    rotations.insert(rotations.end(), {q.x, q.y, q.z, q.w});
  }

  tinygltf::Camera camera;
  camera.type = "perspective";
  camera.name = "camera";
  camera.perspective.yfov = glm::radians(static_cast<double>(track.samples.front().fovYDegrees));
  camera.perspective.aspectRatio = static_cast<double>(track.resolution.x) / track.resolution.y;
  camera.perspective.znear = 0.001;
  camera.perspective.zfar = track.farClip;
  model.cameras.push_back(camera);

  tinygltf::Node node;
  node.name = "camera";
  node.camera = 0;
  node.translation = {translations[0], translations[1], translations[2]};
  node.rotation = {rotations[0], rotations[1], rotations[2], rotations[3]};
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.name = "fracaleido";
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  tinygltf::Animation animation;
  animation.name = "camera";
  const int input = addFloats(model, times, 1, TINYGLTF_TYPE_SCALAR);
  const std::pair<const char*, int> outputs[] = {{"translation", addFloats(model, translations, 3, TINYGLTF_TYPE_VEC3)},
                                                 {"rotation", addFloats(model, rotations, 4, TINYGLTF_TYPE_VEC4)}};
  for (const auto& [target, output] : outputs) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = output;
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = 0;
    channel.target_path = target;
    animation.channels.push_back(channel);
  }
  model.animations.push_back(animation);

  writeGltfFile(path, model);
}

}  // namespace fracaleido::exporting
