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
#include <numeric>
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
    {"shadow", 0.02f, false},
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

// Renders frame `frame` of timelines/`timeline`.yaml at 64x36 (or `resolution`) as an EXR, with `flags`.
Image renderReference(const std::string& timeline, int frame, const std::string& flags = "",
                      const std::string& resolution = "64x36") {
  TempDir dir;
  const std::string path = std::string(FRACALEIDO_SOURCE_DIR) + "/timelines/" + timeline + ".yaml";
  const CommandResult result = runFracaleido("still " + path + " --frame " + std::to_string(frame) + " --resolution " +
                                             resolution + " " + flags + " -o " + (dir / "frame.exr").string());
  EXPECT_EQ(result.exitCode, 0) << result.err;
  return readImage(dir / "frame.exr");
}

// Every channel of `actual` against `expected` (`name`) by kChannels' rules.
void expectMatches(const Image& actual, const Image& expected, const std::string& name) {
  ASSERT_GT(expected.spec.width, 0) << "tests/reference/images/" << name << " (tools/reference-images makes it)";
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

}  // namespace

class ReferenceImage : public ::testing::TestWithParam<Reference> {};

TEST_P(ReferenceImage, EveryChannelMatchesWithinItsTolerance) {
  const Reference ref = GetParam();
  const std::string name = ref.timeline + "-" + std::to_string(ref.frame) + ".exr";
  expectMatches(renderReference(ref.timeline, ref.frame),
                readImage(std::string(FRACALEIDO_SOURCE_DIR) + "/tests/reference/images/" + name), name);
}

// The seed's bare look is one snippet away from the defaults (docs/shading.md, "Defaults"):
// with it, the seed's presets are the pictures they were before the defaults changed
// (images/seed-look/, the references of that time).
TEST(SeedLook, TheSnippetGivesThePresetsTheirFormerPictures) {
  const std::string seedLook =
      "--set render.samples=1 --set light.shadows.enabled=false --set sky.enabled=false --set shading.ambient=0.2 "
      "--set shading.specular=0 --set shading.shininess=4 --set ao.radius=0.1 --set ao.strength=1";
  for (const std::string timeline : {"devils-hedron", "moonflake"}) {
    const std::string name = "seed-look/" + timeline + "-0.exr";
    expectMatches(renderReference(timeline, 0, seedLook),
                  readImage(std::string(FRACALEIDO_SOURCE_DIR) + "/tests/reference/images/" + name), name);
  }
}

// AO that reads (docs/shading.md, "Defaults"): on the seed's presets at every default, 640x360,
// the AO channel's 10th percentile over the hit pixels is at most 0.75, and the darkest
// quartile of those pixels is at least 10 % darker with AO than without.
TEST(DefaultLook, AoDarkensTheCrevicesVisibly) {
  for (const std::string timeline : {"devils-hedron", "moonflake"}) {
    SCOPED_TRACE(timeline);
    const Image on = renderReference(timeline, 0, "", "640x360");
    const Image off = renderReference(timeline, 0, "--set ao.enabled=false", "640x360");
    ASSERT_EQ(on.spec.image_pixels(), off.spec.image_pixels());
    const int r = on.spec.channelindex("R"), g = on.spec.channelindex("G"), b = on.spec.channelindex("B");
    const int a = on.spec.channelindex("A"), ao = on.spec.channelindex("AO");
    const auto luminance = [&](const Image& image, size_t p) {
      return 0.2126 * image.at(p, r) + 0.7152 * image.at(p, g) + 0.0722 * image.at(p, b);
    };
    std::vector<size_t> hits;
    for (size_t p = 0; p < on.spec.image_pixels(); ++p)
      if (on.at(p, a) == 1.0f && off.at(p, a) == 1.0f) hits.push_back(p);
    ASSERT_GT(hits.size(), 10000u);
    std::vector<float> occlusion;
    for (const size_t p : hits) occlusion.push_back(on.at(p, ao));
    const auto tenth = occlusion.begin() + static_cast<std::ptrdiff_t>(occlusion.size() / 10);
    std::nth_element(occlusion.begin(), tenth, occlusion.end());
    EXPECT_LE(*tenth, 0.75f) << "the AO channel's 10th percentile";
    std::sort(hits.begin(), hits.end(), [&](size_t x, size_t y) { return luminance(on, x) < luminance(on, y); });
    hits.resize(hits.size() / 4);
    const double withAo =
        std::accumulate(hits.begin(), hits.end(), 0.0, [&](double sum, size_t p) { return sum + luminance(on, p); });
    const double withoutAo =
        std::accumulate(hits.begin(), hits.end(), 0.0, [&](double sum, size_t p) { return sum + luminance(off, p); });
    EXPECT_LE(withAo, 0.9 * withoutAo) << "the darkest quartile, with AO against without";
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
