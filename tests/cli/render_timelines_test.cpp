// Every timeline in timelines/ renders (at low resolution), as EXR with its channels and as PNG.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <cmath>
#include <vector>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

std::vector<std::filesystem::path> shippedTimelines() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::string(FRACALEIDO_SOURCE_DIR) + "/timelines"))
    if (entry.path().extension() == ".yaml" && entry.path().parent_path().filename() != "sweeps")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

struct Image {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;
  int channel(const std::string& name) const { return spec.channelindex(name); }
  float at(int x, int y, int channel) const {
    return pixels[(static_cast<size_t>(y) * static_cast<size_t>(spec.width) + static_cast<size_t>(x)) *
                      static_cast<size_t>(spec.nchannels) +
                  static_cast<size_t>(channel)];
  }
};

Image readImage(const std::filesystem::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) throw std::runtime_error("cannot open " + path.string());
  Image image{input->spec(), {}};
  image.pixels.resize(image.spec.image_pixels() * static_cast<size_t>(image.spec.nchannels));
  input->read_image(0, 0, 0, image.spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
  return image;
}

}  // namespace

class ShippedTimeline : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(ShippedTimeline, ValidatesAndRendersAtLowResolution) {
  const std::filesystem::path timeline = GetParam();
  ASSERT_EQ(runFracaleido("validate " + timeline.string()).exitCode, 0);
  TempDir dir;
  const auto exr = dir / "frame.exr", png = dir / "frame.png";
  for (const auto& out : {exr, png}) {
    const CommandResult result =
        runFracaleido("still " + timeline.string() + " --time 0 --resolution 64x36 -o " + out.string());
    ASSERT_EQ(result.exitCode, 0) << result.err;
  }
  EXPECT_EQ(fileCount(dir.path()), 2u) << "no temporary files may be left behind";

  const Image image = readImage(exr);
  ASSERT_EQ(image.spec.width, 64);
  ASSERT_EQ(image.spec.height, 36);
  for (const char* name : {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "steps"})
    ASSERT_GE(image.channel(name), 0) << "missing EXR channel " << name;
  const int r = image.channel("R"), g = image.channel("G"), b = image.channel("B"), a = image.channel("A"),
            z = image.channel("Z"), nx = image.channel("N.X"), ny = image.channel("N.Y"), nz = image.channel("N.Z");
  int hits = 0;
  for (int y = 0; y < 36; ++y) {
    for (int x = 0; x < 64; ++x) {
      const float alpha = image.at(x, y, a), depth = image.at(x, y, z);
      // Alpha is coverage: 0/1 with one sample; fractional along silhouettes with
      // render.samples > 1, and below 1 where fog thins the fractal.
      ASSERT_GE(alpha, 0.0f);
      ASSERT_LE(alpha, 1.0f);
      if (alpha > 0.0f) {
        ++hits;
        EXPECT_TRUE(std::isfinite(depth) && depth > 0.0f);
        const float n = std::hypot(image.at(x, y, nx), image.at(x, y, ny), image.at(x, y, nz));
        EXPECT_NEAR(n, 1.0f, 2e-3f);  // half precision
      } else {
        EXPECT_TRUE(std::isinf(depth));
        EXPECT_EQ(image.at(x, y, r) + image.at(x, y, g) + image.at(x, y, b), 0.0f) << "background is not in the EXR";
      }
    }
  }
  // The shipped timelines frame their fractal: it covers part of the picture, not none or all.
  EXPECT_GT(hits, 64 * 36 / 20) << timeline;
  EXPECT_LT(hits, 64 * 36) << timeline;

  const Image display = readImage(png);
  EXPECT_EQ(display.spec.width, 64);
  EXPECT_EQ(display.spec.nchannels, 3);
}

INSTANTIATE_TEST_SUITE_P(Timelines, ShippedTimeline, ::testing::ValuesIn(shippedTimelines()),
                         [](const ::testing::TestParamInfo<std::filesystem::path>& param) {
                           std::string name = param.param.stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace fracaleido::testing
