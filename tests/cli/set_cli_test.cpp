// --set PATH=VALUE on still, render, eval and validate: the value reaches the render, errors
// name the flag (exit 2, nothing written), and the output's timeline hash covers the overrides.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

const std::string kTiny = std::string(FRACALEIDO_TEST_DATA) + "/cli/fixtures/tiny.yaml";

struct Picture {
  std::vector<float> pixels;
  std::string timelineHash;
};

Picture readPicture(const std::filesystem::path& path) {
  Picture picture;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return picture;
  const OIIO::ImageSpec& spec = in->spec();
  picture.pixels.resize(spec.image_pixels() * size_t(spec.nchannels));
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, picture.pixels.data());
  picture.timelineHash = spec.get_string_attribute("fracaleido:timelineHash");
  return picture;
}

double meanDifference(const Picture& a, const Picture& b) {
  if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 1e9;
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
  return sum / double(a.pixels.size());
}

TEST(SetFlag, StillRendersTheOverriddenValue) {
  TempDir dir;
  const auto still = [&](const std::string& name, const std::string& sets) {
    const CommandResult result = runFracaleido("still " + kTiny + " --time 0 " + sets + " -o " + (dir / name).string());
    EXPECT_EQ(result.exitCode, 0) << result.err;
    return readPicture(dir / name);
  };
  const Picture plain = still("plain.png", "");
  const Picture scaled = still("scaled.png", "--set fractal.scale=2.4");
  const Picture same = still("same.png", "--set fractal.scale=2");  // what the file says
  EXPECT_GT(meanDifference(plain, scaled), 0.01);
  EXPECT_EQ(meanDifference(plain, same), 0.0);
  // A --set render is another render, even when it sets what the file has.
  EXPECT_EQ(plain.timelineHash.size(), 16u);
  EXPECT_NE(plain.timelineHash, same.timelineHash);
  EXPECT_NE(scaled.timelineHash, same.timelineHash);
}

TEST(SetFlag, EvalEqualsEvalOfTheEditedFile) {
  TempDir dir;
  std::string yaml = readWholeFile(kTiny);
  yaml.replace(yaml.find("scale: 2"), 8, "scale: 2.2");
  yaml.replace(yaml.find("fov: 60"), 7, "fov: 45");
  yaml += "shading: {ambient: 0.3}\n";
  std::ofstream(dir / "edited.yaml") << yaml;
  const CommandResult edited = runFracaleido("eval " + (dir / "edited.yaml").string() + " --time 0.5");
  const CommandResult set = runFracaleido("eval " + kTiny +
                                          " --time 0.5 --set fractal.scale=2.2 --set camera.fov=45 --set "
                                          "shading.ambient=0.3");
  ASSERT_EQ(edited.exitCode, 0) << edited.err;
  ASSERT_EQ(set.exitCode, 0) << set.err;
  EXPECT_EQ(set.out, edited.out);
  EXPECT_NE(set.out.find("\"ambient\": 0.3"), std::string::npos) << set.out;
}

TEST(SetFlag, ErrorsNameTheFlagExitTwoAndWriteNothing) {
  TempDir dir;
  const std::string bad = "fracaleido: error: --set fractal.scale=abc: fractal.scale: expected a number, got 'abc'\n";
  const CommandResult still =
      runFracaleido("still " + kTiny + " --time 0 --set fractal.scale=abc -o " + (dir / "a.png").string());
  EXPECT_EQ(still.exitCode, 2);
  EXPECT_EQ(still.err, bad);
  const CommandResult render =
      runFracaleido("render " + kTiny + " --set fractal.scale=abc -o '" + (dir / "f_####.png").string() + "'");
  EXPECT_EQ(render.exitCode, 2);
  EXPECT_EQ(render.err, bad);
  const CommandResult eval = runFracaleido("eval --set fractal.scale=abc " + kTiny + " --time 0");
  EXPECT_EQ(eval.exitCode, 2);
  EXPECT_EQ(eval.err, bad);
  EXPECT_EQ(eval.out, "");
  const CommandResult form = runFracaleido("validate " + kTiny + " --set fractal.scale");
  EXPECT_EQ(form.exitCode, 2);
  EXPECT_EQ(form.err, "fracaleido: error: --set: expected PATH=VALUE (e.g. fractal.scale=2.1), got 'fractal.scale'\n");
  const CommandResult range = runFracaleido("validate " + kTiny + " --set fractal.operators[4].box_fold.limit=1");
  EXPECT_EQ(range.exitCode, 2);
  EXPECT_EQ(range.err,
            "fracaleido: error: --set fractal.operators[4].box_fold.limit=1: fractal.operators: has no item [4] (it "
            "has 4: [0] to [3])\n");
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(SetFlag, ValidateChecksEveryFrameOfTheOverriddenTimeline) {
  const CommandResult ok = runFracaleido("validate " + kTiny + " --set output.fps=10");
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_EQ(ok.out, kTiny + ": ok (20 frames, 2 s, 4 operators)\n");
  // A key only at 1 s puts the camera on its target there.
  const CommandResult at =
      runFracaleido("validate " + kTiny +
                    " --set 'camera.position={keys: [{time: 0s, value: [0, 0, 3]}, {time: 1s, value: [0, 0, 0]}]}'");
  EXPECT_EQ(at.exitCode, 2);
  EXPECT_EQ(at.err.rfind("fracaleido: error: --set camera.position={keys: ", 0), 0u) << at.err;
}

}  // namespace
}  // namespace fracaleido::testing
