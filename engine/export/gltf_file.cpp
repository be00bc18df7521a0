#include "export/gltf_file.h"

#include "core/errors.h"
#include "output/atomic_file.h"

namespace fracaleido::exporting {

void writeGltfFile(const std::filesystem::path& path, const tinygltf::Model& model) {
  output::AtomicFile file(path);
  const bool binary = path.extension() == ".glb";
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, file.tempPath().string(), false, true, !binary, binary))
    throw Failure("cannot write '" + path.string() + "' (disk full?)");
  file.commit();
}

}  // namespace fracaleido::exporting
