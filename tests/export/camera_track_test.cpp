// The baked camera's conventions: the up axis, the Y-up turn, ZXY Euler angles that rebuild the
// rotation and never jump by a turn, and a glTF file that reads back with the same samples.
#include <tiny_gltf.h>

#include <gtest/gtest.h>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include "../output/scratch_dir.h"
#include "export/camera_files.h"
#include "export/camera_track.h"
#include "scene/camera_matrices.h"

namespace fracaleido::exporting {
namespace {

glm::mat3 zxy(glm::vec3 degrees) {  // Ry(y) Rx(x) Rz(z)
  return glm::mat3(glm::eulerAngleYXZ(glm::radians(degrees.y), glm::radians(degrees.x), glm::radians(degrees.z)));
}

void expectSameRotation(const glm::mat3& a, const glm::mat3& b) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(a[c][r], b[c][r], 2e-6f) << c << r;
}

CameraTrack orbitTrack() {
  CameraTrack track;
  track.fps = 12;
  track.resolution = {64, 36};
  track.toolVersion = "Fracaleido test";
  for (int f = 0; f < 5; ++f) {
    scene::CameraState camera;
    camera.position = {3 * std::cos(0.7f * static_cast<float>(f)), 0.5f, 3 * std::sin(0.7f * static_cast<float>(f))};
    camera.rollDegrees = 10.0f * static_cast<float>(f);
    const scene::CameraBasis basis = scene::cameraBasis(camera, track.resolution);
    track.samples.push_back({.frame = f + 10, .cameraToWorld = scene::cameraToWorld(basis), .fovYDegrees = 40});
  }
  return track;
}

}  // namespace

TEST(CameraTrack, UpAxisIsZOnlyWhenZLeadsAndPointsUp) {
  EXPECT_EQ(upAxisOf({0, 1, 0}), UpAxis::Y);
  EXPECT_EQ(upAxisOf({0, 0, 1}), UpAxis::Z);
  EXPECT_EQ(upAxisOf({0.2f, 0.3f, 0.9f}), UpAxis::Z);
  EXPECT_EQ(upAxisOf({0, 0, -1}), UpAxis::Y);
  EXPECT_EQ(upAxisOf({1, 0, 0}), UpAxis::Y);
}

TEST(CameraTrack, YUpTurnIsWhatGltfImportersUndo) {
  // Blender's glTF import maps a file's (x, y, z) to (x, -z, y); from a Z-up world we write
  // (x, z, -y), so a point comes back where it was.
  const glm::vec3 ours(1, 2, 3);
  const glm::vec3 file = toYUp(UpAxis::Z) * glm::vec4(ours, 1);
  EXPECT_EQ(file, glm::vec3(1, 3, -2));
  EXPECT_EQ(glm::vec3(file.x, -file.z, file.y), ours);
  EXPECT_EQ(toYUp(UpAxis::Y), glm::mat4(1.0f));
}

TEST(CameraTrack, EulerZxyRebuildsTheRotation) {
  for (const glm::vec3 angles : {glm::vec3{10, 20, 30}, {-80, 170, -45}, {45, -120, 179}, {0, 0, 0}}) {
    const glm::vec3 found = eulerZxyDegrees(zxy(angles), glm::vec3(0));
    expectSameRotation(zxy(found), zxy(angles));
  }
  // Straight up or down (X at +-90 degrees): Z keeps the previous frame's angle.
  const glm::vec3 up = eulerZxyDegrees(zxy({90, 30, 10}), {80, 0, 10});
  EXPECT_NEAR(up.x, 90.0f, 1e-3f);
  EXPECT_NEAR(up.z, 10.0f, 1e-3f);
  expectSameRotation(zxy(up), zxy({90, 30, 10}));
}

TEST(CameraTrack, EulerAnglesContinuePastStraightUp) {
  // Pitching from 80 to 100 degrees: X keeps growing, Y and Z do not turn half round.
  glm::vec3 previous(0, 20, 5);
  for (int f = 0; f <= 20; ++f) {
    const glm::vec3 truth(80.0f + static_cast<float>(f), 20, 5);
    const glm::vec3 angles = eulerZxyDegrees(zxy(truth), previous);
    expectSameRotation(zxy(angles), zxy(truth));
    EXPECT_NEAR(angles.x, truth.x, 1e-2f) << f;
    EXPECT_NEAR(angles.y, 20.0f, 1e-2f) << f;
    EXPECT_NEAR(angles.z, 5.0f, 1e-2f) << f;
    previous = angles;
  }
  // Just short of straight down, the rotation is still rebuilt exactly.
  const glm::vec3 steep(-89.95f, 40, 12);
  expectSameRotation(zxy(eulerZxyDegrees(zxy(steep), {-89, 40, 50})), zxy(steep));
}

TEST(CameraTrack, EulerAnglesContinueAcrossAFullTurn) {
  // A camera yawing round by 15 degrees a frame: Y grows past 180 instead of jumping to -180.
  glm::vec3 previous(0);
  for (int f = 0; f <= 30; ++f) {
    const glm::vec3 angles = eulerZxyDegrees(zxy({5, 15.0f * static_cast<float>(f), 0}), previous);
    EXPECT_NEAR(angles.y, 15.0f * static_cast<float>(f), 1e-3f) << f;
    previous = angles;
  }
}

TEST(CameraTrack, GltfReadsBackWithEverySample) {
  output::testing::ScratchDir dir;
  const CameraTrack track = orbitTrack();
  writeGltfCamera(dir / "cam.glb", track);
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, (dir / "cam.glb").string())) << error;
  EXPECT_EQ(model.asset.generator, "Fracaleido test");
  ASSERT_EQ(model.cameras.size(), 1u);
  EXPECT_NEAR(model.cameras[0].perspective.yfov, glm::radians(40.0), 1e-6);
  EXPECT_NEAR(model.cameras[0].perspective.aspectRatio, 64.0 / 36.0, 1e-6);
  ASSERT_EQ(model.animations.size(), 1u);
  const auto floats = [&](int accessorIndex) {
    const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(accessorIndex)];
    const tinygltf::BufferView& v = model.bufferViews[static_cast<size_t>(a.bufferView)];
    const size_t components = a.type == TINYGLTF_TYPE_SCALAR ? 1 : a.type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
    std::vector<float> out(a.count * components);
    std::memcpy(out.data(), model.buffers[0].data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(float));
    return out;
  };
  for (const tinygltf::AnimationChannel& channel : model.animations[0].channels) {
    const tinygltf::AnimationSampler& sampler = model.animations[0].samplers[static_cast<size_t>(channel.sampler)];
    EXPECT_EQ(sampler.interpolation, "LINEAR");
    const std::vector<float> times = floats(sampler.input), values = floats(sampler.output);
    ASSERT_EQ(times.size(), 5u);
    glm::quat previous(1, 0, 0, 0);
    for (size_t i = 0; i < 5; ++i) {
      EXPECT_FLOAT_EQ(times[i], static_cast<float>(i + 10) / 12.0f) << "time = frame / fps";
      const glm::mat4& m = track.samples[i].cameraToWorld;
      if (channel.target_path == "translation") {
        for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(values[3 * i + static_cast<size_t>(k)], m[3][k]);
      } else {
        const glm::quat q(values[4 * i + 3], values[4 * i], values[4 * i + 1], values[4 * i + 2]);
        expectSameRotation(glm::mat3_cast(q), glm::mat3(m));
        EXPECT_GE(glm::dot(q, previous), 0.0f) << "consecutive rotations take the short way";
        previous = q;
      }
    }
  }
}

TEST(CameraTrack, ChanHasALinePerFrameThatRebuildsTheCamera) {
  output::testing::ScratchDir dir;
  const CameraTrack track = orbitTrack();
  writeChanCamera(dir / "cam.chan", track);
  std::ifstream in(dir / "cam.chan");
  for (const CameraSample& sample : track.samples) {
    int frame = 0;
    glm::vec3 t, r;
    float fov = 0;
    ASSERT_TRUE(in >> frame >> t.x >> t.y >> t.z >> r.x >> r.y >> r.z >> fov);
    EXPECT_EQ(frame, sample.frame);
    EXPECT_EQ(t, glm::vec3(sample.cameraToWorld[3]));
    expectSameRotation(zxy(r), glm::mat3(sample.cameraToWorld));
    EXPECT_EQ(fov, 40.0f);
  }
  std::string rest;
  EXPECT_FALSE(in >> rest) << "nothing after the last frame";
}

}  // namespace fracaleido::exporting
