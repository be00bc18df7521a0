#include "job/color_setup.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "color/builtin_config.h"
#include "core/aovs.h"
#include "core/errors.h"
#include "output/atomic_file.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

namespace fs = std::filesystem;
using color::NamedSetting;
using color::SettingOrigin;

std::optional<NamedSetting> fromFlag(const std::optional<std::string>& value, const char* flag) {
  if (!value) return std::nullopt;
  return NamedSetting{*value, SettingOrigin::fromFlag(flag)};
}

// A timeline key counts only where it is written (see the constructor's comment).
std::optional<NamedSetting> fromKey(const timeline::Timeline* timeline,
                                    const timeline::Param<std::string> timeline::ColorManagementSettings::*member,
                                    const char* key) {
  if (!timeline) return std::nullopt;
  const timeline::Param<std::string>& param = timeline->colorManagement.*member;
  if (param.defaulted) return std::nullopt;
  return NamedSetting{param.value, SettingOrigin::fromKey(param.loc, key)};
}

template <class T>
std::optional<T> firstOf(std::optional<T> a, std::optional<T> b) {
  return a ? a : b;
}

color::ColorConfig loadConfig(const ColorRequest& request, const timeline::Timeline* timeline) {
  std::optional<NamedSetting> timelineConfig =
      fromKey(timeline, &timeline::ColorManagementSettings::config, "color_management.config");
  if (timelineConfig && timelineConfig->value != "builtin") {
    const fs::path written = timelineConfig->value;
    if (written.is_relative())
      timelineConfig->value = (fs::path(timeline->displayPath).parent_path() / written).string();
  }
  return color::ColorConfig::load(
      color::chooseConfig(fromFlag(request.ocio, "--ocio"), timelineConfig, std::getenv("OCIO")));
}

color::DisplayView chooseDisplayView(const color::ColorConfig& config, const ColorRequest& request,
                                     const timeline::Timeline* timeline, OutputKind kind) {
  using Settings = timeline::ColorManagementSettings;
  color::DisplayRequest names;
  names.display = firstOf(fromFlag(request.display, "--display"),
                          fromKey(timeline, &Settings::display, "color_management.display"));
  names.view = firstOf(fromFlag(request.view, "--view"), fromKey(timeline, &Settings::view, "color_management.view"));
  names.look = firstOf(fromFlag(request.look, "--look"), fromKey(timeline, &Settings::look, "color_management.look"));
  return color::resolveDisplayView(config, names, kind);
}

output::DisplayEncoding outputEncoding(color::DisplayEncoding encoding) {
  switch (encoding) {
    case color::DisplayEncoding::Srgb:
      return output::DisplayEncoding::Srgb;
    case color::DisplayEncoding::Bt1886:
      return output::DisplayEncoding::Bt1886;
    case color::DisplayEncoding::Other:
      return output::DisplayEncoding::Other;
  }
  return output::DisplayEncoding::Other;
}

std::string checkedInputSpace(const color::ColorConfig& config, const std::optional<NamedSetting>& inputSpace) {
  if (!inputSpace) return "";
  if (!config.hasColorSpace(inputSpace->value))
    inputSpace->origin.fail("colour space '" + inputSpace->value + "' is not in " + config.name() +
                            " (use the config the frames were rendered with: --ocio FILE)");
  return inputSpace->value;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

ColorSetup::ColorSetup(const ColorRequest& request, const timeline::Timeline* timeline, OutputKind kind,
                       const std::optional<NamedSetting>& inputSpace)
    : config_(loadConfig(request, timeline)),
      processor_(config_, chooseDisplayView(config_, request, timeline, kind), checkedInputSpace(config_, inputSpace)),
      convertsFromRec709_(config_.workingSpace().fromLinearRec709 != glm::mat3(1.0f)) {}

namespace {

// RGB triplets `stride` floats apart, in place.
void convertColors(std::vector<float>& values, size_t stride, const glm::mat3& m) {
  for (size_t i = 0; i + 2 < values.size(); i += stride) {
    const glm::vec3 converted = m * glm::vec3(values[i], values[i + 1], values[i + 2]);
    values[i] = converted.r;
    values[i + 1] = converted.g;
    values[i + 2] = converted.b;
  }
}

}  // namespace

void ColorSetup::toWorkingSpace(FrameBuffers& frame) const {
  if (!convertsFromRec709_) return;
  const glm::mat3& m = config_.workingSpace().fromLinearRec709;
  convertColors(frame.rgba, 4, m);  // premultiplied stays premultiplied: the matrix is linear
  for (size_t row = 0; row < kAovs.size(); ++row)
    if (kAovs[row].color) convertColors(frame.aovs[row], 3, m);  // albedo; not positions or normals
  convertColors(frame.background, 3, m);
}

glm::vec3 ColorSetup::toWorkingSpace(glm::vec3 linearRec709) const {
  return convertsFromRec709_ ? config_.workingSpace().fromLinearRec709 * linearRec709 : linearRec709;
}

output::DisplayTransform ColorSetup::displayTransform(float exposureStops) const {
  output::DisplayTransform transform;
  // The processor shares its OCIO state, so the copy in the callback is cheap and outlives this setup.
  transform.encode = [processor = processor_, exposureStops](std::span<float> rgb) {
    processor.apply(rgb, exposureStops);
  };
  transform.colorSpace = displayView().colorSpace;
  transform.encoding = outputEncoding(displayView().encoding);
  return transform;
}

output::SceneColorSpace ColorSetup::sceneColorSpace() const {
  return {config_.workingSpace().name, config_.workingSpace().chromaticities};
}

output::ImageWriteSettings imageWriteSettings(const ColorSetup& colors, glm::vec3 backgroundLinearRec709,
                                              float exposureStops, int displayBits, output::ImageMetadata metadata) {
  output::ImageWriteSettings settings;
  settings.backgroundLinear = colors.toWorkingSpace(backgroundLinearRec709);
  settings.display = colors.displayTransform(exposureStops);
  settings.displayBits = displayBits;
  settings.sceneColorSpace = colors.sceneColorSpace();
  settings.metadata = std::move(metadata);
  return settings;
}

output::DisplayEncoding displayEncodingOf(const std::string& colorSpace) {
  return outputEncoding(color::displayEncodingOf(colorSpace));
}

std::vector<std::string> describeColors(const ColorRequest& request) {
  const color::ColorConfig config = loadConfig(request, nullptr);
  const color::WorkingSpace& working = config.workingSpace();
  std::vector<std::string> lines;
  lines.push_back("config: " + config.source().describe());
  lines.push_back("working space (scene_linear): " + working.name);
  lines.push_back("colour spaces:");
  for (const std::string& space : config.colorSpaces()) {
    const std::string description = config.colorSpaceDescription(space);
    lines.push_back("  " + space + (description.empty() ? "" : ": " + description));
  }
  lines.push_back("displays and views (the first is the default):");
  for (const std::string& display : config.displays())
    lines.push_back("  " + display + ": " + joined(config.views(display)));
  // Which view suits what: each view once, as the config describes it.
  std::vector<std::string> described;
  bool header = false;
  for (const std::string& display : config.displays())
    for (const std::string& view : config.views(display)) {
      if (std::ranges::find(described, view) != described.end()) continue;
      described.push_back(view);
      const std::string description = config.viewDescription(display, view);
      if (description.empty()) continue;
      if (!header) lines.push_back("views:");
      header = true;
      lines.push_back("  " + view + ": " + description);
    }
  const std::vector<std::string> looks = config.looks();
  lines.push_back("looks:" + std::string(looks.empty() ? " none" : ""));
  for (const std::string& look : looks) lines.push_back("  " + look);
  return lines;
}

void writeBuiltinColorConfig(const fs::path& file) {
  output::checkOutputFolder(file.parent_path(), "--write-config");
  output::writeTextFileAtomically(file, color::builtinConfigText());
}

}  // namespace fracaleido::job
