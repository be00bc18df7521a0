// The mesh as PLY and OBJ (written directly: both are a few lines of format) and glTF (tinygltf).
#include "export/mesh_files.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <glm/common.hpp>
#include <limits>

#include "core/color_math.h"
#include "core/errors.h"
#include "core/number_text.h"
#include "core/utf8.h"
#include "export/gltf_file.h"
#include "output/atomic_file.h"

namespace fracaleido::exporting {
namespace {

static_assert(std::endian::native == std::endian::little, "PLY is written as binary_little_endian");

template <typename T>
void put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}

// Streams into a temporary file renamed at the end: a mesh of tens of millions of triangles is
// never held twice, as the text of a file and as the mesh.
void writeAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  output::AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary | std::ios::trunc);
    std::vector<char> buffer(size_t{1} << 20);
    out.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    write(out);
    if (!out.flush()) throw Failure("cannot write '" + path.string() + "' (disk full?)");
  }
  file.commit();
}

uint8_t srgbByte(float linear) {
  return static_cast<uint8_t>(std::lround(std::clamp(linearToSrgb(linear), 0.0f, 1.0f) * 255.0f));
}

// One line of a file's header: no control characters (a path with a newline would end a PLY
// header or an OBJ comment early).
std::string header(const MeshFileInfo& info) {
  std::string text = info.toolVersion + "; timeline " + info.timelinePath + "; time " +
                     shortestNumber(static_cast<float>(info.timeSeconds)) + " s; voxel " + shortestNumber(info.voxel);
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = '?';
  return text;
}

}  // namespace

void writePlyMesh(const std::filesystem::path& path, const Mesh& mesh, const MeshFileInfo& info) {
  writeAtomically(path, [&](std::ostream& out) {
    out << "ply\nformat binary_little_endian 1.0\n";
    out << "comment " << header(info) << "\n";
    out << "comment our world's axes (up " << (info.up == UpAxis::Z ? "+Z" : "+Y") << "), world units\n";
    out << "element vertex " << mesh.positions.size() << "\n";
    out << "property float x\nproperty float y\nproperty float z\n";
    out << "property float nx\nproperty float ny\nproperty float nz\n";
    out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out << "element face " << mesh.triangles() << "\n";
    out << "property list uchar int vertex_indices\nend_header\n";
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      for (int k = 0; k < 3; ++k) put(out, mesh.positions[v][k]);
      for (int k = 0; k < 3; ++k) put(out, mesh.normals[v][k]);
      for (int k = 0; k < 3; ++k) put(out, srgbByte(mesh.colors[v][k]));
    }
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
      put(out, uint8_t{3});
      for (size_t k = 0; k < 3; ++k) put(out, static_cast<int32_t>(mesh.indices[i + k]));
    }
  });
}

void writeObjMesh(const std::filesystem::path& path, const Mesh& mesh, const MeshFileInfo& info) {
  const glm::mat4 yUp = toYUp(info.up);
  writeAtomically(path, [&](std::ostream& out) {
    out << "# " << header(info) << "\n# Y-up, world units; v x y z r g b (sRGB-encoded colour 0..1)\n";
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec3 p = yUp * glm::vec4(mesh.positions[v], 1.0f);
      out << "v " << shortestNumber(p.x) << ' ' << shortestNumber(p.y) << ' ' << shortestNumber(p.z);
      // Blender's and MeshLab's OBJ readers take these as sRGB-encoded, as PLY's bytes are.
      for (int k = 0; k < 3; ++k) out << ' ' << shortestNumber(std::clamp(linearToSrgb(mesh.colors[v][k]), 0.0f, 1.0f));
      out << '\n';
    }
    for (const glm::vec3& normal : mesh.normals) {
      const glm::vec3 n = yUp * glm::vec4(normal, 0.0f);
      out << "vn " << shortestNumber(n.x) << ' ' << shortestNumber(n.y) << ' ' << shortestNumber(n.z) << '\n';
    }
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
      out << 'f';
      for (size_t k = 0; k < 3; ++k) {
        const uint32_t index = mesh.indices[i + k] + 1;
        out << ' ' << index << "//" << index;
      }
      out << '\n';
    }
  });
}

void writeGltfMesh(const std::filesystem::path& path, const Mesh& mesh, const MeshFileInfo& info) {
  const glm::mat4 yUp = toYUp(info.up);
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = validUtf8(info.toolVersion);
  tinygltf::Value::Object extras;
  extras["timeline"] = tinygltf::Value(validUtf8(info.timelinePath));
  extras["timeSeconds"] = tinygltf::Value(info.timeSeconds);
  extras["voxel"] = tinygltf::Value(static_cast<double>(info.voxel));
  model.asset.extras = tinygltf::Value(extras);
  model.buffers.resize(1);
  std::vector<unsigned char>& bytes = model.buffers[0].data;

  const auto addView = [&](const void* data, size_t size, int target) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = size;
    view.target = target;
    bytes.resize(bytes.size() + size);
    std::memcpy(bytes.data() + view.byteOffset, data, size);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
  };
  const auto addVec3s = [&](const std::vector<glm::vec3>& values, bool withBounds) {
    tinygltf::Accessor accessor;
    accessor.bufferView = addView(values.data(), values.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = values.size();
    accessor.type = TINYGLTF_TYPE_VEC3;
    if (withBounds) {  // required for POSITION
      glm::vec3 low(std::numeric_limits<float>::infinity()), high(-std::numeric_limits<float>::infinity());
      for (const glm::vec3& v : values) {
        low = glm::min(low, v);
        high = glm::max(high, v);
      }
      accessor.minValues = {low.x, low.y, low.z};
      accessor.maxValues = {high.x, high.y, high.z};
    }
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size()) - 1;
  };

  std::vector<glm::vec3> positions, normals, colors;
  positions.reserve(mesh.positions.size());
  normals.reserve(mesh.normals.size());
  for (const glm::vec3& p : mesh.positions) positions.push_back(yUp * glm::vec4(p, 1.0f));
  for (const glm::vec3& n : mesh.normals) normals.push_back(yUp * glm::vec4(n, 0.0f));
  for (const glm::vec3& c : mesh.colors) colors.push_back(glm::clamp(c, 0.0f, 1.0f));

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = addVec3s(positions, true);
  primitive.attributes["NORMAL"] = addVec3s(normals, false);
  primitive.attributes["COLOR_0"] = addVec3s(colors, false);
  tinygltf::Accessor indices;
  indices.bufferView =
      addView(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  indices.count = mesh.indices.size();
  indices.type = TINYGLTF_TYPE_SCALAR;
  model.accessors.push_back(indices);
  primitive.indices = static_cast<int>(model.accessors.size()) - 1;

  tinygltf::Mesh gltfMesh;
  gltfMesh.name = "fractal";
  gltfMesh.primitives.push_back(primitive);
  model.meshes.push_back(gltfMesh);
  tinygltf::Node node;
  node.name = "fractal";
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  writeGltfFile(path, model);
}

}  // namespace fracaleido::exporting
