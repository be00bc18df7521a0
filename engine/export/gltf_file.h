#pragma once
// A tinygltf model to a file, atomically: binary for .glb, JSON with the buffers embedded
// (base64) for .gltf. Internal to engine/export (it names tinygltf's types).
#include <tiny_gltf.h>

#include <filesystem>

namespace fracaleido::exporting {

// Failure when the file cannot be written.
void writeGltfFile(const std::filesystem::path& path, const tinygltf::Model& model);

}  // namespace fracaleido::exporting
