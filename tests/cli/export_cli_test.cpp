// `fracaleido export camera` end to end: what it writes and says, and the bad input it refuses
// (exit 2, a located message, nothing written). No device: the camera needs no render.
#include <gtest/gtest.h>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

namespace fs = std::filesystem;

const std::string kTimeline = R"(version: 1
output: {resolution: [64, 36], fps: 10, frames: 4}
fractal:
  operators:
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1.0}
camera:
  position: {keys: [{time: 0, value: [0, 0, 4]}, {time: 0.3, value: [1, 0, 4]}]}
  fov: {keys: [{time: 0, value: 40}, {time: 0.3, value: 30}]}
  aperture: 0.05
)";

struct Folder {
  TempDir dir;
  fs::path timeline = dir / "t.yaml";
  Folder() { std::ofstream(timeline) << kTimeline; }
  std::string exportTo(const std::string& name, const std::string& more = "") const {
    return "export camera '" + timeline.string() + "' -o '" + (dir / name).string() + "' " + more;
  }
};

size_t lineCount(const std::string& text) { return static_cast<size_t>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST(ExportCamera, WritesOneSamplePerFrameAndSaysWhatTheFormatDrops) {
  Folder folder;
  const CommandResult chan = runFracaleido(folder.exportTo("cam.chan", "--frames 1-3"));
  EXPECT_EQ(chan.exitCode, 0) << chan.err;
  EXPECT_EQ(chan.out, "wrote " + (folder.dir / "cam.chan").string() + " (camera, 3 frames)\n");
  EXPECT_EQ(chan.err,
            "fracaleido: warning: -o: a .chan file has no depth of field: camera.aperture and focus_distance are not "
            "in it (a .usda has them)\n");
  const std::string text = readWholeFile(folder.dir / "cam.chan");
  EXPECT_EQ(lineCount(text), 3u);
  EXPECT_EQ(text.substr(0, 2), "1 ");

  const CommandResult glb = runFracaleido(folder.exportTo("cam.glb"));
  EXPECT_EQ(glb.exitCode, 0) << glb.err;
  EXPECT_EQ(glb.out, "wrote " + (folder.dir / "cam.glb").string() + " (camera, 4 frames)\n");
  EXPECT_NE(glb.err.find("fracaleido: warning: -o: camera.fov changes over the frames, and glTF cannot animate a "
                         "field of view: wrote frame 0's 40 degrees (a .chan or .usda keeps every frame's)\n"),
            std::string::npos)
      << glb.err;
  EXPECT_EQ(readWholeFile(folder.dir / "cam.glb").substr(0, 4), "glTF");
}

TEST(ExportCamera, RefusesWhatItCannotWriteAndWritesNothing) {
  Folder folder;
  const CommandResult fbx = runFracaleido(folder.exportTo("cam.fbx"));
  EXPECT_EQ(fbx.exitCode, 2);
  EXPECT_EQ(fbx.err, "fracaleido: error: -o: '" + (folder.dir / "cam.fbx").string() +
                         "': expected a camera file ending in .glb, .gltf (glTF 2.0), .chan (Nuke) or .usda (USD)\n");

  const CommandResult frames = runFracaleido(folder.exportTo("cam.usda", "--frames 2-9"));
  EXPECT_EQ(frames.exitCode, 2);
  EXPECT_NE(frames.err.find("fracaleido: error: --frames: "), std::string::npos) << frames.err;

  // The camera reaches its look_at point at the last frame only: found before anything is written.
  std::string reaching = kTimeline;
  reaching.replace(reaching.find("[1, 0, 4]"), 9, "[0, 0, 0]");
  std::ofstream(folder.timeline) << reaching;
  const CommandResult bad = runFracaleido(folder.exportTo("cam.usda"));
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find(folder.timeline.string() + ":7:"), std::string::npos) << "located: " << bad.err;
  EXPECT_FALSE(fs::exists(folder.dir / "cam.usda"));
  EXPECT_EQ(std::distance(fs::directory_iterator(folder.dir.path()), fs::directory_iterator()), 1)
      << "nothing but the timeline in the folder";
}

TEST(ExportCamera, NeverReplacesAFileUnlessAsked) {
  Folder folder;
  std::ofstream(folder.dir / "cam.usda") << "mine";
  const CommandResult refused = runFracaleido(folder.exportTo("cam.usda"));
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_EQ(refused.err, "fracaleido: error: -o: '" + (folder.dir / "cam.usda").string() +
                             "' already exists: give --overwrite to replace it\n");
  EXPECT_EQ(readWholeFile(folder.dir / "cam.usda"), "mine");
  const CommandResult replaced = runFracaleido(folder.exportTo("cam.usda", "--overwrite"));
  EXPECT_EQ(replaced.exitCode, 0) << replaced.err;
  EXPECT_EQ(readWholeFile(folder.dir / "cam.usda").substr(0, 10), "#usda 1.0\n");
}

}  // namespace fracaleido::testing
