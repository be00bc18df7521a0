#include "color/config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../output/scratch_dir.h"
#include "color/builtin_config.h"
#include "color_test_support.h"
#include "core/errors.h"

namespace fracaleido::color {
namespace {

using namespace color::testing;
using output::testing::ScratchDir;

const Chromaticities kRec709 = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
const Chromaticities kAp1 = {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f};

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

// ---- The built-in config ------------------------------------------------------------------

TEST(BuiltinConfig, EmbedsTheShippedFileVerbatim) {
  EXPECT_EQ(builtinConfigText(),
            readText(std::filesystem::path(FRACALEIDO_SOURCE_DIR) / "engine/color/fracaleido.ocio"));
}

TEST(BuiltinConfig, WorkingSpaceIsLinearRec709) {
  const WorkingSpace& working = ColorConfig::builtin().workingSpace();
  EXPECT_EQ(working.name, "lin_rec709");
  ASSERT_TRUE(working.chromaticities);
  EXPECT_EQ(*working.chromaticities, kRec709);
  EXPECT_EQ(working.fromLinearRec709, glm::mat3(1.0f));  // exactly: the built-in config costs nothing
}

TEST(BuiltinConfig, HasTheSpacesDisplaysViewsAndLooksOfTheDocs) {
  const ColorConfig config = ColorConfig::builtin();
  EXPECT_TRUE(config.isBuiltin());
  EXPECT_EQ(config.displays(), (std::vector<std::string>{"sRGB", "Rec.1886"}));
  EXPECT_EQ(config.defaultDisplay(), "sRGB");
  const std::vector<std::string> views = {"Standard", "ACES 1.0 - SDR Video", "Raw"};
  EXPECT_EQ(config.views("sRGB"), views);
  EXPECT_EQ(config.views("Rec.1886"), views);
  EXPECT_EQ(config.defaultView("Rec.1886"), "Standard");
  EXPECT_TRUE(config.views("Rec.2020").empty());
  EXPECT_EQ(config.looks(), (std::vector<std::string>{"ACES 1.3 Reference Gamut Compression"}));
  EXPECT_EQ(config.colorSpaces(),
            (std::vector<std::string>{"CIE-XYZ-D65", "sRGB - Display", "Rec.1886 Rec.709 - Display", "lin_rec709",
                                      "ACEScg", "ACES2065-1", "sRGB - Texture", "raw"}));
  EXPECT_TRUE(config.hasColorSpace("lin_ap1"));       // an alias
  EXPECT_TRUE(config.hasColorSpace("scene_linear"));  // a role
  EXPECT_FALSE(config.hasColorSpace("ACEScct"));
  EXPECT_EQ(config.displayColorSpace("Rec.1886", "ACES 1.0 - SDR Video"), "Rec.1886 Rec.709 - Display");
  EXPECT_EQ(config.displayColorSpace("sRGB", "Raw"), "raw");
}

// ---- Precedence: --ocio, then color_management.config, then $OCIO, then built-in --------------

TEST(ChooseConfig, FlagBeatsTimelineKeyAndEnvironment) {
  const ConfigSource source =
      chooseConfig(flag("a.ocio", "--ocio"), key("b.ocio", "color_management.config"), "c.ocio");
  EXPECT_EQ(source.file, std::filesystem::path("a.ocio"));
  EXPECT_EQ(source.describe(), "a.ocio (from --ocio)");
}

TEST(ChooseConfig, WrittenTimelineKeyBeatsEnvironment) {
  const ConfigSource source = chooseConfig(std::nullopt, key("b.ocio", "color_management.config"), "c.ocio");
  EXPECT_EQ(source.file, std::filesystem::path("b.ocio"));
  EXPECT_EQ(source.describe(), "b.ocio (from color_management.config)");
}

TEST(ChooseConfig, WrittenBuiltinPinsTheBuiltinConfigEvenWithOcioSet) {
  const ConfigSource source = chooseConfig(std::nullopt, key("builtin", "color_management.config"), "c.ocio");
  EXPECT_FALSE(source.file);
  EXPECT_EQ(source.describe(), "built-in (from color_management.config)");
  EXPECT_FALSE(chooseConfig(flag("builtin", "--ocio"), std::nullopt, "c.ocio").file);
}

TEST(ChooseConfig, EnvironmentWhenNothingIsWrittenThenBuiltin) {
  const ConfigSource fromEnvironment = chooseConfig(std::nullopt, std::nullopt, "studio/config.ocio");
  EXPECT_EQ(fromEnvironment.file, std::filesystem::path("studio/config.ocio"));
  EXPECT_EQ(fromEnvironment.describe(), "studio/config.ocio (from $OCIO)");
  EXPECT_FALSE(chooseConfig(std::nullopt, std::nullopt, "").file);  // empty counts as unset
  EXPECT_FALSE(chooseConfig(std::nullopt, std::nullopt, nullptr).file);
  EXPECT_EQ(chooseConfig(std::nullopt, std::nullopt, nullptr).describe(), "built-in");
}

// ---- Loading a studio config --------------------------------------------------------------

TEST(StudioConfig, WorkingSpaceIsItsSceneLinearRoleRecognisedAsAcescg) {
  const ColorConfig config = studioConfig();
  EXPECT_FALSE(config.isBuiltin());
  const WorkingSpace& working = config.workingSpace();
  EXPECT_EQ(working.name, "ACEScg");
  ASSERT_TRUE(working.chromaticities);
  EXPECT_EQ(*working.chromaticities, kAp1);
  // Rec.709 -> AP1 with the Bradford adaptation D65 -> ACES white (the ACES project's matrix).
  const float expected[3][3] = {
      {0.6130974f, 0.3395231f, 0.0473795f}, {0.0701937f, 0.9163539f, 0.0134524f}, {0.0206156f, 0.1095698f, 0.8698151f}};
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column)
      EXPECT_NEAR(working.fromLinearRec709[column][row], expected[row][column], 2e-4) << row << "," << column;
}

TEST(StudioConfig, DisplaysAndViewsAreItsOwn) {
  const ColorConfig config = studioConfig();
  EXPECT_EQ(config.displays(), (std::vector<std::string>{"sRGB - Display", "Rec.1886 Rec.709 - Display"}));
  EXPECT_EQ(config.defaultView("sRGB - Display"), "ACES 1.0 - SDR Video");
  EXPECT_TRUE(config.looks().empty());
  EXPECT_EQ(config.source().describe(), fixture("studio_acescg.ocio").string() + " (from --ocio)");
}

TEST(StudioConfig, WithoutAnAcesInterchangeRoleThePrimariesAreUnknown) {
  ScratchDir dir;
  std::string text = readText(fixture("studio_acescg.ocio"));
  text.replace(text.find("  aces_interchange: ACES2065-1\n"), std::string("  aces_interchange: ACES2065-1\n").size(),
               "");
  writeText(dir / "no_interchange.ocio", text);
  const WorkingSpace working =
      ColorConfig::load({dir / "no_interchange.ocio", SettingOrigin::fromFlag("--ocio")}).workingSpace();
  EXPECT_EQ(working.name, "ACEScg");
  EXPECT_FALSE(working.chromaticities);  // no chromaticities rather than wrong ones
  EXPECT_EQ(working.fromLinearRec709, glm::mat3(1.0f));
}

// ---- Errors point where the config was chosen ------------------------------------------------

TEST(LoadConfig, MissingFileFromAFlagIsAUsageError) {
  try {
    ColorConfig::load({"nowhere/studio.ocio", SettingOrigin::fromFlag("--ocio")});
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "fracaleido: error: --ocio: cannot read OCIO config 'nowhere/studio.ocio': no such file");
  }
}

TEST(LoadConfig, MissingFileFromTheTimelineIsAnInputErrorAtTheKey) {
  try {
    ColorConfig::load(
        {"nowhere.ocio", SettingOrigin::fromKey(FileLoc{"shot.yaml", 14, 11}, "color_management.config")});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "shot.yaml:14:11: error: color_management.config: cannot read OCIO config 'nowhere.ocio': no such file");
  }
}

TEST(LoadConfig, MissingFileFromTheEnvironmentNamesOcio) {
  try {
    ColorConfig::load(chooseConfig(std::nullopt, std::nullopt, "/nonexistent/config.ocio"));
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "fracaleido: error: $OCIO: cannot read OCIO config '/nonexistent/config.ocio': no such file");
  }
}

TEST(LoadConfig, NotAConfigIsAUsageErrorWithOciosReason) {
  ScratchDir dir;
  writeText(dir / "broken.ocio", "ocio_profile_version: 2\ncolorspaces: [\n");
  try {
    ColorConfig::load({dir / "broken.ocio", SettingOrigin::fromFlag("--ocio")});
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    const std::string prefix =
        "fracaleido: error: --ocio: cannot load OCIO config '" + (dir / "broken.ocio").string() + "': ";
    EXPECT_EQ(std::string(e.what()).substr(0, prefix.size()), prefix) << e.what();
    EXPECT_GT(std::string(e.what()).size(), prefix.size());  // OCIO's own reason follows
  }
}

TEST(LoadConfig, ConfigWithoutSceneLinearRoleIsRefused) {
  ScratchDir dir;
  std::string text = readText(fixture("studio_acescg.ocio"));
  text.replace(text.find("  scene_linear: ACEScg\n"), std::string("  scene_linear: ACEScg\n").size(), "");
  writeText(dir / "no_role.ocio", text);
  try {
    ColorConfig::load({dir / "no_role.ocio", SettingOrigin::fromFlag("--ocio")});
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), ("fracaleido: error: --ocio: OCIO config '" + (dir / "no_role.ocio").string() +
                            "' has no scene_linear role (Fracaleido renders in that colour space)")
                               .c_str());
  }
}

}  // namespace
}  // namespace fracaleido::color
