// Colour management from the command line: `colors`, --ocio / --display / --view / --look,
// the config precedence with $OCIO, and the real tools (oiiotool, ocioconvert) as clients of
// what `still` writes. Renders are tiny (64x36) on lavapipe.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

const std::string kFixtures = std::string(FRACALEIDO_TEST_DATA) + "/cli/fixtures/";
const std::string kTiny = kFixtures + "tiny.yaml";
const std::string kStudio = std::string(FRACALEIDO_TEST_DATA) + "/color/fixtures/studio_acescg.ocio";
// The developer's own $OCIO must not change what these tests expect.
const std::string kNoOcio = "env -u OCIO";

// For /bin/sh (no paths with quotes in these tests).
std::string shellQuoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// stdout and stderr of a shell command, and its exit code.
CommandResult runTool(const std::string& command) {
  TempDir scratch;
  const std::string full = command + " >" + shellQuoted(scratch / "out") + " 2>&1";
  const int status = std::system(full.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readWholeFile(scratch / "out"), ""};
}

std::vector<float> readRgb(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> all(spec.image_pixels() * size_t(spec.nchannels));
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data());
  std::vector<float> rgb;
  for (size_t i = 0; i < spec.image_pixels(); ++i)
    for (size_t c = 0; c < 3; ++c) rgb.push_back(std::clamp(all[i * size_t(spec.nchannels) + c], 0.0f, 1.0f));
  return rgb;
}

float largestDifference(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size() || a.empty()) return 1e9f;
  float largest = 0;
  for (size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(a[i] - b[i]));
  return largest;
}

// What ocioconvert makes of our EXR for a display/view (its R G B A, copied out by oiiotool).
std::vector<float> ocioconvertView(const TempDir& dir, const std::string& config, const std::string& exr,
                                   const std::string& inputSpace, const std::string& display, const std::string& view) {
  EXPECT_EQ(
      runTool("oiiotool " + shellQuoted(dir / exr) + " --ch R,G,B,A -o " + shellQuoted(dir / "rgba.exr")).exitCode, 0);
  const CommandResult convert =
      runTool("OCIO=" + shellQuoted(config) + " ocioconvert --view " + shellQuoted(dir / "rgba.exr") + " '" +
              inputSpace + "' " + shellQuoted(dir / "ocio.exr") + " '" + display + "' '" + view + "'");
  EXPECT_EQ(convert.exitCode, 0) << convert.out;
  return readRgb(dir / "ocio.exr");
}

// --overwrite: some tests render to one name twice, and a render here must leave stderr empty.
std::string stillTo(const std::filesystem::path& output, const std::string& flags = "") {
  return "still " + kTiny + " --time 0.5 --overwrite -o " + shellQuoted(output) + (flags.empty() ? "" : " " + flags);
}

void writeText(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

// A render that must succeed, with the Vulkan validation layer on: exit 0 and nothing on stderr.
bool renders(const std::string& arguments, const std::string& environment = kNoOcio) {
  const CommandResult result = runFracaleido(arguments, environment + " FRACALEIDO_VULKAN_VALIDATION=1");
  EXPECT_EQ(result.exitCode, 0) << arguments << "\n" << result.err;
  EXPECT_EQ(result.err, "") << arguments;
  return result.exitCode == 0;
}

// ---- `fracaleido colors` -------------------------------------------------------------------

TEST(ColorsCommand, ListsTheBuiltinConfig) {
  const CommandResult result = runFracaleido("colors", kNoOcio);
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(result.out.starts_with("config: built-in\nworking space (scene_linear): lin_rec709\ncolour spaces:\n"))
      << result.out;
  for (const char* line :
       {"\n  ACEScg: ACEScg (AP1 primaries, ACES white), the ACES working space\n",
        "\n  sRGB: Standard, ACES 1.0 - SDR Video, Raw\n", "\n  Rec.1886: Standard, ACES 1.0 - SDR Video, Raw\n",
        // Which view suits what (issue 31): each view once, from its view transform's description.
        "\nviews:\n  Standard: Scene-linear light shown as display light, values above 1 clipped; the colours as "
        "written (a dark background stays as dark as its numbers); for matching other renderers and exact colours\n"
        "  ACES 1.0 - SDR Video: The ACES 1.0 RRT + SDR video ODT, a filmic tone curve; highlights roll off instead of "
        "clipping and shadows deepen (a background of 0.098 shows as 0.012); for bright scenes, glow and strong "
        "lights\n  Raw: Not colour (depth, normals, step counts); never transformed\n",
        "\nlooks:\n  ACES 1.3 Reference Gamut Compression\n"})
    EXPECT_NE(result.out.find(line), std::string::npos) << line;
}

TEST(ColorsCommand, TakesOcioFromTheEnvironmentAndTheFlagBeatsIt) {
  const CommandResult fromEnvironment = runFracaleido("colors", "OCIO=" + shellQuoted(kStudio));
  EXPECT_EQ(fromEnvironment.exitCode, 0) << fromEnvironment.err;
  EXPECT_TRUE(
      fromEnvironment.out.starts_with("config: " + kStudio + " (from $OCIO)\nworking space (scene_linear): ACEScg\n"))
      << fromEnvironment.out;
  EXPECT_NE(fromEnvironment.out.find("\n  sRGB - Display: ACES 1.0 - SDR Video, Un-tone-mapped\n"), std::string::npos);
  EXPECT_NE(fromEnvironment.out.find("\nlooks: none\n"), std::string::npos);
  const CommandResult flag = runFracaleido("colors --ocio builtin", "OCIO=" + shellQuoted(kStudio));
  EXPECT_TRUE(flag.out.starts_with("config: built-in (from --ocio)\n")) << flag.out;
}

TEST(ColorsCommand, WritesTheBuiltinConfigForOcioTools) {
  TempDir dir;
  const CommandResult result = runFracaleido("colors --write-config " + shellQuoted(dir / "fracaleido.ocio"));
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.out, "wrote " + (dir / "fracaleido.ocio").string() + " (the built-in OCIO config)\n");
  EXPECT_EQ(readWholeFile(dir / "fracaleido.ocio"),
            readWholeFile(std::string(FRACALEIDO_SOURCE_DIR) + "/engine/color/fracaleido.ocio"));
  const CommandResult check = runTool("ociocheck --iconfig " + shellQuoted(dir / "fracaleido.ocio"));
  EXPECT_EQ(check.exitCode, 0) << check.out;
  EXPECT_NE(check.out.find("passed"), std::string::npos) << check.out;
  const CommandResult missing = runFracaleido("colors --write-config " + shellQuoted(dir / "no" / "x.ocio"));
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_EQ(missing.err,
            "fracaleido: error: --write-config: the folder '" + (dir / "no").string() + "' does not exist\n");
}

// ---- Bad colour input: exit 2, before rendering, nothing written ------------------------------

TEST(ColorFlags, BadNamesAndConfigsExitTwoAndWriteNothing) {
  TempDir dir;
  struct Case {
    std::string flags, message;
    std::string output = "a.png";
  };
  const Case cases[] = {
      {"--display sRBG",
       "fracaleido: error: --display: unknown display 'sRBG' (did you mean 'sRGB'?); the displays of the built-in "
       "config are sRGB, Rec.1886\n"},
      {"--display Rec.1886 --view Filmic",
       "fracaleido: error: --view: display 'Rec.1886' has no view 'Filmic'; its views are Standard, ACES 1.0 - SDR "
       "Video, Raw\n"},
      {"--look Gamut",
       "fracaleido: error: --look: unknown look 'Gamut'; the looks of the built-in config are ACES 1.3 Reference "
       "Gamut Compression\n"},
      {"--ocio " + shellQuoted(dir / "missing.ocio"),
       "fracaleido: error: --ocio: cannot read OCIO config '" + (dir / "missing.ocio").string() + "': no such file\n"},
      {"--bit-depth 16", "fracaleido: error: --bit-depth: JPEG holds 8 bits only\n", "b.jpg"},
  };
  for (const Case& c : cases) {
    const CommandResult result = runFracaleido(stillTo(dir / c.output, c.flags), kNoOcio);
    EXPECT_EQ(result.exitCode, 2) << c.flags;
    EXPECT_EQ(result.err, c.message) << c.flags;
  }
  const CommandResult environment = runFracaleido(stillTo(dir / "a.png"), "OCIO=" + shellQuoted(dir / "gone.ocio"));
  EXPECT_EQ(environment.exitCode, 2);
  EXPECT_EQ(environment.err,
            "fracaleido: error: $OCIO: cannot read OCIO config '" + (dir / "gone.ocio").string() + "': no such file\n");
  EXPECT_EQ(fileCount(dir.path()), 0u);
}

TEST(ColorFlags, ATimelineKeyErrorNamesItsPlace) {
  TempDir dir;
  writeText(dir / "shot.yaml", readWholeFile(kTiny) + "color_management: {display: sRGB, view: Standart}\n");
  const CommandResult result =
      runFracaleido("still " + shellQuoted(dir / "shot.yaml") + " --time 0 -o " + shellQuoted(dir / "a.png"), kNoOcio);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_EQ(result.err, (dir / "shot.yaml").string() +
                            ":14:41: error: color_management.view: display 'sRGB' has no view 'Standart' (did you "
                            "mean 'Standard'?); its views are Standard, ACES 1.0 - SDR Video, Raw\n");
  EXPECT_EQ(fileCount(dir.path()), 1u);  // only the timeline
  const CommandResult validate = runFracaleido("validate " + shellQuoted(dir / "shot.yaml"), kNoOcio);
  EXPECT_EQ(validate.exitCode, 2);
  EXPECT_EQ(validate.err, result.err);  // validate checks the colour keys against the config too
}

// ---- What still writes, with the real tools as clients ---------------------------------------

TEST(ColorOutput, OiiotoolListsOurExrChannelsAndColourMetadata) {
  TempDir dir;
  ASSERT_TRUE(renders(stillTo(dir / "a.exr")));
  const CommandResult info = runTool("oiiotool --info -v " + shellQuoted(dir / "a.exr"));
  ASSERT_EQ(info.exitCode, 0) << info.out;
  for (const char* expected :
       {"64 x   36", "channel list: R (half), G (half), B (half), A (half), Z (float)", "compression: \"zip\"",
        "chromaticities: 0.64, 0.33, 0.3, 0.6, 0.15, 0.06, 0.3127, 0.329", "fracaleido:colorSpace: \"lin_rec709\"",
        "fracaleido:frame: 12", "fracaleido:timeSeconds: 0.5", "fracaleido:timelineHash: \"",
        "Software: \"Fracaleido 0.1.0\""})
    EXPECT_NE(info.out.find(expected), std::string::npos) << expected << "\n" << info.out;
}

TEST(ColorOutput, OcioconvertOfOurExrGivesOurPng) {
  TempDir dir;
  ASSERT_TRUE(renders(stillTo(dir / "a.exr")));
  ASSERT_EQ(runFracaleido("colors --write-config " + shellQuoted(dir / "fracaleido.ocio")).exitCode, 0);
  for (const std::string view : {"Standard", "ACES 1.0 - SDR Video"}) {
    const std::string flags = "--display Rec.1886 --view '" + view + "'";
    ASSERT_TRUE(renders(stillTo(dir / "a.png", flags)));
    const std::vector<float> reference =
        ocioconvertView(dir, (dir / "fracaleido.ocio").string(), "a.exr", "lin_rec709", "Rec.1886", view);
    EXPECT_LE(largestDifference(readRgb(dir / "a.png"), reference), 1.0f / 255.0f) << view;
  }
}

TEST(ColorOutput, AStudioConfigWithOcioDecidesWorkingSpaceDisplayAndView) {
  TempDir dir;
  const std::string ocio = "--ocio " + shellQuoted(kStudio);
  ASSERT_TRUE(renders(stillTo(dir / "a.exr", ocio)));
  ASSERT_TRUE(renders(stillTo(dir / "a.png", ocio + " --bit-depth 16")));

  const CommandResult info = runTool("oiiotool --info -v " + shellQuoted(dir / "a.exr"));
  EXPECT_NE(info.out.find("fracaleido:colorSpace: \"ACEScg\""), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("chromaticities: 0.713, 0.293, 0.165, 0.83, 0.128, 0.044, 0.32168, 0.33767"),
            std::string::npos)
      << info.out;
  // The PNG went through the studio config's default display and view, from ACEScg.
  const std::vector<float> reference =
      ocioconvertView(dir, kStudio, "a.exr", "ACEScg", "sRGB - Display", "ACES 1.0 - SDR Video");
  EXPECT_LE(largestDifference(readRgb(dir / "a.png"), reference), 1.0f / 255.0f);

  // The same frame in the built-in config's ACES view: the same picture (the renderer shades in
  // Rec.709 either way and ACEScg is converted exactly), within a code or two.
  ASSERT_TRUE(renders(stillTo(dir / "builtin.png", "--bit-depth 16 --view 'ACES 1.0 - SDR Video'")));
  EXPECT_LE(largestDifference(readRgb(dir / "a.png"), readRgb(dir / "builtin.png")), 2.0f / 255.0f);
}

TEST(ColorOutput, OcioEnvironmentAppliesUnlessTheTimelineChoosesAConfig) {
  TempDir dir;
  const auto workingSpaceOf = [&](const std::string& exr) {
    const std::string text = runTool("oiiotool --info -v " + shellQuoted(dir / exr)).out;
    const size_t at = text.find("fracaleido:colorSpace: \"");
    return at == std::string::npos ? std::string("?") : text.substr(at + 24, text.find('"', at + 24) - at - 24);
  };
  const std::string studioEnvironment = "OCIO=" + shellQuoted(kStudio);
  ASSERT_TRUE(renders(stillTo(dir / "env.exr"), studioEnvironment));
  EXPECT_EQ(workingSpaceOf("env.exr"), "ACEScg");

  writeText(dir / "pinned.yaml", readWholeFile(kTiny) + "color_management: {config: builtin}\n");
  ASSERT_TRUE(renders("still " + shellQuoted(dir / "pinned.yaml") + " --time 0 -o " + shellQuoted(dir / "pinned.exr"),
                      studioEnvironment));
  EXPECT_EQ(workingSpaceOf("pinned.exr"), "lin_rec709");

  // A relative config path is relative to the timeline's folder, wherever fracaleido runs.
  std::filesystem::create_directories(dir / "shots");
  std::filesystem::copy_file(kStudio, dir / "shots" / "studio.ocio");
  writeText(dir / "shots" / "shot.yaml", readWholeFile(kTiny) + "color_management: {config: studio.ocio}\n");
  ASSERT_TRUE(
      renders("still " + shellQuoted(dir / "shots" / "shot.yaml") + " --time 0 -o " + shellQuoted(dir / "rel.exr"),
              "cd / && " + kNoOcio));
  EXPECT_EQ(workingSpaceOf("rel.exr"), "ACEScg");
}

}  // namespace
}  // namespace fracaleido::testing
