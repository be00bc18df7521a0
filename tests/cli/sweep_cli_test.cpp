// `fracaleido sweep` end to end: the variants, manifest and contact sheet it writes, that each
// variant is the timeline with its values (the same pixels as `still --set`, the same numbers
// as `eval --set`), --resume, --shard, and bad sweep files refused before anything is written.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

namespace fs = std::filesystem;

const std::string kTimelines = std::string(FRACALEIDO_SOURCE_DIR) + "/timelines/";

void writeFile(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// 2 x 2 stills of Devils Hedron at 32x18: a number and a vector axis.
std::string hedronSweep() {
  return "timeline: " + kTimelines +
         "devils-hedron.yaml\n"
         "axes:\n"
         "  - {param: fractal.scale, values: [1.8, 2.2]}\n"
         "  - {param: camera.position, values: [[-1.32, -2.15, 1.15], [-1.5, -2, 1.3]]}\n"
         "output: {resolution: [32, 18]}\n";
}

struct Pixels {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

Pixels readPixels(const fs::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) throw std::runtime_error("cannot open " + path.string());
  Pixels p{input->spec().width, input->spec().height, {}};
  p.rgb.resize(static_cast<size_t>(p.width) * static_cast<size_t>(p.height) * 3);
  input->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, p.rgb.data());
  return p;
}

double meanDifference(const Pixels& a, const Pixels& b) {
  double sum = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(a.rgb[i] - b.rgb[i]);
  return sum / static_cast<double>(a.rgb.size());
}

std::vector<std::string> namesIn(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return {names.begin(), names.end()};
}

TEST(SweepCli, ProductStillsManifestAndContactSheet) {
  TempDir dir;
  writeFile(dir / "s.yaml", hedronSweep());
  const fs::path out = dir / "out";
  const CommandResult result = runFracaleido("sweep " + (dir / "s.yaml").string() + " -o " + out.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("rendering 4 of 4 variants (0-3) into " + out.string() + " at 32x18\n"), std::string::npos)
      << result.out;
  for (int i = 0; i < 4; ++i)
    EXPECT_NE(result.out.find("variant " + std::to_string(i) + " done (" + std::to_string(i + 1) + "/4)"),
              std::string::npos)
        << result.out;
  EXPECT_EQ(namesIn(out),
            (std::vector<std::string>{"contact_sheet.png", "manifest.csv", "manifest.json", "variant_0000.png",
                                      "variant_0001.png", "variant_0002.png", "variant_0003.png"}));
  EXPECT_EQ(readWholeFile(out / "manifest.csv"),
            "index,file,fractal.scale,camera.position\n0,variant_0000.png,1.8,-1.32 -2.15 1.15\n"
            "1,variant_0001.png,1.8,-1.5 -2 1.3\n2,variant_0002.png,2.2,-1.32 -2.15 1.15\n3,variant_0003.png,2.2,-1.5 "
            "-2 1.3\n");
  EXPECT_NE(readWholeFile(out / "manifest.json")
                .find("{\"index\": 3, \"file\": \"variant_0003.png\", \"values\": {\"fractal.scale\": 2.2, "
                      "\"camera.position\": [-1.5, -2, 1.3]}}"),
            std::string::npos);

  // Renders differ where the parameters differ.
  std::vector<Pixels> images;
  for (int i = 0; i < 4; ++i) images.push_back(readPixels(out / ("variant_000" + std::to_string(i) + ".png")));
  for (const Pixels& image : images) {
    ASSERT_EQ(image.width, 32);
    ASSERT_EQ(image.height, 18);
  }
  for (size_t a = 0; a < 4; ++a)
    for (size_t b = a + 1; b < 4; ++b) EXPECT_GT(meanDifference(images[a], images[b]), 0.005) << a << " vs " << b;

  // Variant 3 is the timeline with its manifest row set: the same pixels as `still --set` ...
  const std::string set = " --set fractal.scale=2.2 --set 'camera.position=[-1.5, -2, 1.3]'";
  const fs::path still = dir / "still.png";
  ASSERT_EQ(runFracaleido("still " + kTimelines + "devils-hedron.yaml --time 0 --resolution 32x18" + set + " -o " +
                          still.string())
                .exitCode,
            0);
  EXPECT_EQ(meanDifference(readPixels(still), images[3]), 0.0);
  // ... and `eval --set` prints the manifest's numbers.
  const CommandResult eval = runFracaleido("eval " + kTimelines + "devils-hedron.yaml --time 0" + set);
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  EXPECT_NE(eval.out.find("\"scale\": 2.2"), std::string::npos) << eval.out;
  EXPECT_NE(eval.out.find("\"position\": [-1.5, -2, 1.3]"), std::string::npos) << eval.out;

  // The contact sheet: 2 x 2 cells of 160x90 with two label lines (36 px), 6 px apart.
  const Pixels sheet = readPixels(out / "contact_sheet.png");
  EXPECT_EQ(sheet.width, 2 * 160 + 3 * 6);
  EXPECT_EQ(sheet.height, 2 * (90 + 36) + 3 * 6);
}

TEST(SweepCli, APlaneFoldsDistanceSweepsLikeAnyNumber) {
  // The Menger sponge's slab fold moved off 1/3: each variant is `still --set` of its value.
  TempDir dir;
  writeFile(dir / "s.yaml", "timeline: " + kTimelines +
                                "menger-sponge.yaml\n"
                                "axes:\n"
                                "  - {param: \"fractal.operators[6].plane_fold.distance\", values: [0.2, 0.45]}\n"
                                "output: {resolution: [48, 27]}\n");
  const fs::path out = dir / "out";
  const CommandResult result = runFracaleido("sweep " + (dir / "s.yaml").string() + " -o " + out.string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Pixels first = readPixels(out / "variant_0000.png"), second = readPixels(out / "variant_0001.png");
  EXPECT_GT(meanDifference(first, second), 0.005);
  const fs::path still = dir / "still.png";
  ASSERT_EQ(runFracaleido(
                "still " + kTimelines +
                "menger-sponge.yaml --time 0 --resolution 48x27 --set fractal.operators[6].plane_fold.distance=0.45 "
                "-o " +
                still.string())
                .exitCode,
            0);
  EXPECT_EQ(meanDifference(readPixels(still), second), 0.0);
}

TEST(SweepCli, ExistingVariantsResumeAndOverwrite) {
  TempDir dir;
  writeFile(dir / "s.yaml", hedronSweep());
  const std::string sweep = "sweep " + (dir / "s.yaml").string() + " -o " + (dir / "out").string();
  ASSERT_EQ(runFracaleido(sweep).exitCode, 0);

  const CommandResult again = runFracaleido(sweep);
  EXPECT_EQ(again.exitCode, 2);
  EXPECT_EQ(again.err, "fracaleido: error: -o: '" + (dir / "out").string() +
                           "' already holds 4 of this sweep's variants (0-3): give --resume to render only the missing "
                           "ones, or --overwrite to replace them\n");

  fs::remove(dir / "out" / "variant_0002.png");
  fs::remove(dir / "out" / "contact_sheet.png");
  writeFile(dir / "out" / "variant_0002.tmp-abc123.png", "half");  // a killed run's leftover
  const CommandResult resumed = runFracaleido(sweep + " --resume");
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("removed 1 leftover temporary file\n"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("rendering 1 of 4 variants (2) into"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("variant 2 done (1/1)"), std::string::npos) << resumed.out;
  EXPECT_EQ(namesIn(dir / "out").size(), 7u);

  const CommandResult nothing = runFracaleido(sweep + " --resume");
  ASSERT_EQ(nothing.exitCode, 0);
  EXPECT_NE(nothing.out.find("nothing to render in " + (dir / "out").string() + ", 4 already there\n"),
            std::string::npos)
      << nothing.out;
  const CommandResult overwritten = runFracaleido(sweep + " --overwrite");
  ASSERT_EQ(overwritten.exitCode, 0);
  EXPECT_NE(overwritten.out.find("variant 3 done (4/4)"), std::string::npos);
}

TEST(SweepCli, ShardsSplitTheVariantsAndTheLastWritesTheSheet) {
  TempDir dir;
  writeFile(dir / "s.yaml", hedronSweep());
  const std::string sweep = "sweep " + (dir / "s.yaml").string() + " -o " + (dir / "out").string();
  const CommandResult first = runFracaleido(sweep + " --shard 1/2");
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_NE(first.out.find("rendering 2 of 4 variants (1,3) into"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("contact sheet: waiting for 2 variants (other shards)\n"), std::string::npos) << first.out;
  EXPECT_EQ(namesIn(dir / "out"),
            (std::vector<std::string>{"manifest.csv", "manifest.json", "variant_0001.png", "variant_0003.png"}));
  const std::string csv = readWholeFile(dir / "out" / "manifest.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << "the manifest lists every variant";

  const CommandResult second = runFracaleido(sweep + " --shard 0/2");
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_NE(second.out.find("rendering 2 of 4 variants (0,2) into"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find("wrote " + (dir / "out" / "contact_sheet.png").string()), std::string::npos);
  EXPECT_EQ(namesIn(dir / "out").size(), 7u);
}

TEST(SweepCli, ClipsAreFoldersOfFrames) {
  TempDir dir;
  writeFile(dir / "s.yaml", "timeline: " + kTimelines +
                                "sphere-fold-morph.yaml\nframe_range: 10-11\nmode: zip\n"
                                "axes:\n  - {param: fractal.scale, values: [1.9, 2.1]}\n"
                                "output: {resolution: [32, 18]}\n");
  const CommandResult result = runFracaleido("sweep " + (dir / "s.yaml").string() + " -o " + (dir / "out").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.out.find("rendering 2 of 2 variants (0,1) into " + (dir / "out").string() +
                            " at 32x18, clips of 2 frames\n"),
            std::string::npos)
      << result.out;
  for (const char* variant : {"variant_0000", "variant_0001"})
    EXPECT_EQ(namesIn(dir / "out" / variant), (std::vector<std::string>{"f_0010.png", "f_0011.png"}));
  EXPECT_EQ(readWholeFile(dir / "out" / "manifest.csv"),
            "index,file,fractal.scale\n0,variant_0000/f_####.png,1.9\n1,variant_0001/f_####.png,2.1\n");
  EXPECT_TRUE(fs::exists(dir / "out" / "contact_sheet.png"));
}

TEST(SweepCli, BadSweepFilesExitTwoAndWriteNothing) {
  TempDir dir;
  const std::string hedron = "timeline: " + kTimelines + "devils-hedron.yaml\n";
  const auto refused = [&](const std::string& text, const std::string& flags = "") {
    writeFile(dir / "s.yaml", text);
    const CommandResult r =
        runFracaleido("sweep " + (dir / "s.yaml").string() + " -o " + (dir / "out").string() + flags);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << "nothing may be written";
    return r.err;
  };
  const std::string s = (dir / "s.yaml").string();
  EXPECT_EQ(refused(hedron + "mode: zip\naxes:\n  - {param: fractal.scale, values: [1, 2]}\n"
                             "  - {param: fractal.iterations, values: [5]}\n"),
            s + ":5:5: error: axes[1]: mode zip pairs the axes' values, so every axis needs as many as axes[0] (2); "
                "this one has 1\n");
  EXPECT_EQ(refused(hedron + "axes:\n  - {param: fractal.scale, values: [2, 0]}\n"),
            s + ":3:5: error: axes[0]: variant 1 sets fractal.scale = 0: must not be zero, got 0\n");
  EXPECT_EQ(refused("timeline: missing.yaml\naxes:\n  - {param: fractal.scale, values: [2]}\n"),
            s + ":1:11: error: timeline: '" + (dir / "missing.yaml").string() +
                "': cannot read file: No such file or directory\n");
  EXPECT_EQ(refused(hedron + "frame_range: 0-5\naxes:\n  - {param: fractal.scale, values: [2]}\n"),
            s + ":2:14: error: frame_range: frame 5 is past the last frame of the timeline (0)\n");
  EXPECT_EQ(refused(hedron + "axes:\n  - {param: fractal.scale, values: [2]}\n", " --shard 2/2"),
            "fracaleido: error: --shard: I must be between 0 and N-1 in I/N, got '2/2'\n");
  EXPECT_EQ(refused(hedron + "axes:\n  - {param: fractal.scale, values: [2]}\n", " --font /nonexistent.ttf"),
            "fracaleido: error: --font: cannot read the font file '/nonexistent.ttf'\n");
  // A path the timeline does not have: the axis, and the message of --set for that path.
  const std::string typo = refused(hedron + "axes:\n  - {param: fractal.scael, values: [2]}\n");
  const std::string start = s + ":3:5: error: axes[0]: variant 0 sets fractal.scael = 2: ";
  EXPECT_EQ(typo.substr(0, start.size()), start) << typo;
  EXPECT_NE(typo.find("did you mean 'scale'?"), std::string::npos) << typo;
}

// Every shipped sweep renders (tiny), with a manifest row and an image per variant.
TEST(SweepCli, ShippedSweepsRender) {
  for (const auto& entry : fs::directory_iterator(kTimelines + "sweeps")) {
    if (entry.path().extension() != ".yaml") continue;
    TempDir dir;
    const CommandResult r =
        runFracaleido("sweep " + entry.path().string() + " --resolution 32x18 -o " + (dir / "out").string());
    ASSERT_EQ(r.exitCode, 0) << entry.path() << ": " << r.err;
    const std::string csv = readWholeFile(dir / "out" / "manifest.csv");
    const auto rows = static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;
    EXPECT_GE(rows, 2u) << entry.path();
    EXPECT_EQ(namesIn(dir / "out").size(), rows + 3) << entry.path() << ": the variants, two manifests and the sheet";
  }
}

}  // namespace
}  // namespace fracaleido::testing
