#include <cstring>
#include <sstream>

#include "color/builtin_config.h"
#include "color/config_impl.h"

namespace fracaleido::color {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& text) { return "'" + text + "'"; }

OCIO::ConstConfigRcPtr parseConfig(const ConfigSource& source) {
  if (!source.file) {
    std::istringstream text{std::string(builtinConfigText())};
    return OCIO::Config::CreateFromStream(text);
  }
  const fs::path& file = *source.file;
  std::error_code error;
  if (!fs::is_regular_file(file, error))
    source.origin.fail("cannot read OCIO config " + quoted(file.string()) +
                       (fs::exists(file, error) ? ": not a file" : ": no such file"));
  try {
    // CreateFromFile (not a stream) so that the config's LUT paths resolve against its folder.
    return OCIO::Config::CreateFromFile(file.c_str());
  } catch (const OCIO::Exception& e) {
    source.origin.fail("cannot load OCIO config " + quoted(file.string()) + ": " + e.what());
  }
}

std::shared_ptr<ColorConfig::Impl> makeImpl(const ConfigSource& source) {
  auto impl = std::make_shared<ColorConfig::Impl>();
  impl->source = source;
  impl->config = parseConfig(source);
  const std::string where = source.file ? "OCIO config " + quoted(source.file->string()) : "the built-in config";
  try {
    impl->config->validate();
  } catch (const OCIO::Exception& e) {
    source.origin.fail(where + " is not valid: " + e.what());
  }
  if (!impl->config->hasRole(OCIO::ROLE_SCENE_LINEAR))
    source.origin.fail(where + " has no scene_linear role (Fracaleido renders in that colour space)");
  impl->workingSpace = describeWorkingSpace(impl->config);
  return impl;
}

}  // namespace

ColorConfig ColorConfig::builtin() {
  // Parsed once per process: every job and test shares the same immutable config.
  static const std::shared_ptr<const Impl> kBuiltin = makeImpl(ConfigSource{});
  return ColorConfig(kBuiltin);
}

ColorConfig ColorConfig::load(const ConfigSource& source) {
  if (!source.file) {
    ColorConfig config = builtin();
    if (source.origin.name().empty()) return config;
    auto impl = std::make_shared<Impl>(config.impl());  // same config, remembering what chose it
    impl->source = source;
    return ColorConfig(std::move(impl));
  }
  return ColorConfig(makeImpl(source));
}

const ConfigSource& ColorConfig::source() const { return impl_->source; }

std::string ColorConfig::name() const {
  return isBuiltin() ? "the built-in config" : "OCIO config " + quoted(source().file->string());
}
const WorkingSpace& ColorConfig::workingSpace() const { return impl_->workingSpace; }

std::vector<std::string> ColorConfig::colorSpaces() const {
  const OCIO::ConstConfigRcPtr& config = impl_->config;
  std::vector<std::string> names;
  const int count = config->getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ACTIVE);
  for (int i = 0; i < count; ++i)
    names.emplace_back(config->getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ACTIVE, i));
  return names;
}

std::vector<std::string> ColorConfig::displays() const {
  std::vector<std::string> names;
  for (int i = 0; i < impl_->config->getNumDisplays(); ++i) names.emplace_back(impl_->config->getDisplay(i));
  return names;
}

std::string ColorConfig::defaultDisplay() const { return impl_->config->getDefaultDisplay(); }

std::vector<std::string> ColorConfig::views(const std::string& display) const {
  std::vector<std::string> names;
  const int count = impl_->config->getNumViews(display.c_str());
  for (int i = 0; i < count; ++i) names.emplace_back(impl_->config->getView(display.c_str(), i));
  return names;
}

std::string ColorConfig::defaultView(const std::string& display) const {
  return impl_->config->getDefaultView(display.c_str());
}

std::vector<std::string> ColorConfig::looks() const {
  std::vector<std::string> names;
  for (int i = 0; i < impl_->config->getNumLooks(); ++i) names.emplace_back(impl_->config->getLookNameByIndex(i));
  return names;
}

bool ColorConfig::hasColorSpace(const std::string& name) const {
  return impl_->config->getColorSpace(name.c_str()) != nullptr;
}

std::string ColorConfig::colorSpaceDescription(const std::string& name) const {
  const OCIO::ConstColorSpaceRcPtr space = impl_->config->getColorSpace(name.c_str());
  return space ? space->getDescription() : "";
}

std::string ColorConfig::viewDescription(const std::string& display, const std::string& view) const {
  const char* transformName = impl_->config->getDisplayViewTransformName(display.c_str(), view.c_str());
  if (transformName && *transformName) {
    const OCIO::ConstViewTransformRcPtr transform = impl_->config->getViewTransform(transformName);
    if (transform && transform->getDescription() && *transform->getDescription()) return transform->getDescription();
  }
  return colorSpaceDescription(displayColorSpace(display, view));
}

std::string ColorConfig::displayColorSpace(const std::string& display, const std::string& view) const {
  const char* name = impl_->config->getDisplayViewColorSpaceName(display.c_str(), view.c_str());
  const OCIO::ConstColorSpaceRcPtr space = impl_->config->getColorSpace(name);
  return space ? space->getName() : name;  // a role or alias becomes the colour space's own name
}

}  // namespace fracaleido::color
