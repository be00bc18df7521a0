// Each shipped timeline, rendered at 64x36 as an EXR with every AOV, against the reference in
// tests/reference/images/ (tools/reference-images writes them; regenerate them only for a
// change that is meant to change the pictures, and say so in its commit).
//
// Tolerances: lavapipe renders the same bits run after run on one machine, but another CPU
// (other SIMD widths in llvmpipe) or a GPU rounds differently, and near a silhouette or a fold
// a rounding can flip a pixel from hit to miss. So each channel may differ by more than its
// tolerance at no more than 2 % of the pixels (edge flips), and its mean difference over the
// pixels both renders hit stays below a tenth of that tolerance: a shift of the whole picture
// fails both.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../cli/run_command.h"

namespace fracaleido::testing {
namespace {

struct Reference {
  std::string timeline;  // in timelines/
  int frame = 0;
};

// tests/reference/references.txt: "timeline frame" per line, '#' comments.
std::vector<Reference> references() {
  std::ifstream list(std::string(FRACALEIDO_SOURCE_DIR) + "/tests/reference/references.txt");
  std::vector<Reference> out;
  std::string line;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Reference ref;
    if (fields >> ref.timeline >> ref.frame) out.push_back(ref);
  }
  return out;
}

struct ChannelRule {
  const char* name;
  float tolerance;  // per pixel; for Z and steps relative to the reference's value
  bool relative;
};

constexpr ChannelRule kChannels[] = {
    {"R", 0.01f, false},
    {"G", 0.01f, false},
    {"B", 0.01f, false},
    {"A", 0.01f, false},
    {"Z", 0.002f, true},
    {"N.X", 0.02f, false},
    {"N.Y", 0.02f, false},
    {"N.Z", 0.02f, false},
    {"AO", 0.02f, false},
    {"albedo.R", 0.01f, false},
    {"albedo.G", 0.01f, false},
    {"albedo.B", 0.01f, false},
    {"trap.X", 0.01f, false},
    {"trap.Y", 0.01f, false},
    {"trap.Z", 0.01f, false},
    {"steps", 0.05f, true},
    // World units: about the Z tolerance at these frames' depths (1 to 4).
    {"P.X", 0.005f, false},
    {"P.Y", 0.005f, false},
    {"P.Z", 0.005f, false},
};

constexpr double kFlippedShare = 0.02;

struct Image {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;
  float at(size_t pixel, int channel) const {
    return pixels[pixel * static_cast<size_t>(spec.nchannels) + static_cast<size_t>(channel)];
  }
};

Image readImage(const std::filesystem::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) return {};
  Image image{input->spec(), {}};
  image.pixels.resize(image.spec.image_pixels() * static_cast<size_t>(image.spec.nchannels));
  input->read_image(0, 0, 0, image.spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
  return image;
}

}  // namespace

class ReferenceImage : public ::testing::TestWithParam<Reference> {};

TEST_P(ReferenceImage, EveryChannelMatchesWithinItsTolerance) {
  const Reference ref = GetParam();
  const std::string name = ref.timeline + "-" + std::to_string(ref.frame) + ".exr";
  const Image expected = readImage(std::string(FRACALEIDO_SOURCE_DIR) + "/tests/reference/images/" + name);
  ASSERT_GT(expected.spec.width, 0) << "tests/reference/images/" << name << " (tools/reference-images makes it)";

  TempDir dir;
  const std::string timeline = std::string(FRACALEIDO_SOURCE_DIR) + "/timelines/" + ref.timeline + ".yaml";
  const CommandResult result = runFracaleido("still " + timeline + " --frame " + std::to_string(ref.frame) +
                                             " --resolution 64x36 -o " + (dir / "frame.exr").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Image actual = readImage(dir / "frame.exr");
  ASSERT_EQ(actual.spec.width, expected.spec.width);
  ASSERT_EQ(actual.spec.height, expected.spec.height);

  // Every channel the render has is compared: a new AOV comes with its tolerance here (and
  // references regenerated with it).
  for (const std::string& channel : actual.spec.channelnames)
    EXPECT_TRUE(std::any_of(std::begin(kChannels), std::end(kChannels),
                            [&](const ChannelRule& rule) { return channel == rule.name; }))
        << "channel " << channel << " has no rule in kChannels";

  const size_t pixels = expected.spec.image_pixels();
  const int alphaA = actual.spec.channelindex("A"), alphaE = expected.spec.channelindex("A");
  for (const ChannelRule& rule : kChannels) {
    SCOPED_TRACE(std::string(name) + " channel " + rule.name);
    const int a = actual.spec.channelindex(rule.name), e = expected.spec.channelindex(rule.name);
    ASSERT_GE(a, 0) << "the render has no channel " << rule.name;
    ASSERT_GE(e, 0) << "the reference has no channel " << rule.name;
    size_t beyond = 0, bothHit = 0;
    double sum = 0;
    for (size_t p = 0; p < pixels; ++p) {
      const float x = actual.at(p, a), y = expected.at(p, e);
      const bool hit = actual.at(p, alphaA) > 0 && expected.at(p, alphaE) > 0;
      if (std::isinf(x) || std::isinf(y)) {  // Z where nothing was hit
        beyond += x == y ? 0 : 1;
        continue;
      }
      const double scale = rule.relative ? std::max(1.0, std::abs(double(y))) : 1.0;
      const double difference = std::abs(double(x) - double(y)) / scale;
      beyond += difference > rule.tolerance ? 1 : 0;
      if (hit) {
        sum += difference;
        ++bothHit;
      }
    }
    EXPECT_LE(double(beyond), kFlippedShare * double(pixels)) << beyond << " of " << pixels << " pixels differ";
    if (bothHit > 0) {
      EXPECT_LE(sum / double(bothHit), 0.1 * rule.tolerance) << "mean difference";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedTimelines, ReferenceImage, ::testing::ValuesIn(references()),
                         [](const ::testing::TestParamInfo<Reference>& param) {
                           std::string name = param.param.timeline + "_" + std::to_string(param.param.frame);
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace fracaleido::testing
