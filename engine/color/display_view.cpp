#include "color/display_view.h"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <vector>

#include "core/suggest.h"

namespace fracaleido::color {
namespace {

constexpr const char* kBuiltinImageDisplay = "sRGB";
constexpr const char* kBuiltinVideoDisplay = "Rec.1886";

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool contains(const std::string& haystack, std::string_view needle) {
  return lowercase(haystack).find(needle) != std::string::npos;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// Throws at the setting's origin unless its value is one of `names`.
void requireOneOf(const NamedSetting& setting, const std::vector<std::string>& names, const std::string& what,
                  const std::string& listLabel) {
  if (std::find(names.begin(), names.end(), setting.value) != names.end()) return;
  const std::vector<std::string_view> candidates(names.begin(), names.end());
  std::string message = what + " '" + setting.value + "'" + didYouMean(setting.value, candidates);
  message += names.empty() ? "; " + listLabel + " none" : "; " + listLabel + " " + joined(names);
  setting.origin.fail(message);
}

std::string defaultDisplay(const ColorConfig& config, OutputKind kind) {
  if (config.isBuiltin()) return kind == OutputKind::Image ? kBuiltinImageDisplay : kBuiltinVideoDisplay;
  if (kind == OutputKind::Video)
    for (const std::string& display : config.displays())
      if (contains(display, "1886") || contains(display, "709")) return display;
  return config.defaultDisplay();
}

}  // namespace

DisplayEncoding displayEncodingOf(const std::string& colorSpace) {
  if (contains(colorSpace, "srgb")) return DisplayEncoding::Srgb;
  if (contains(colorSpace, "1886") || contains(colorSpace, "709")) return DisplayEncoding::Bt1886;
  return DisplayEncoding::Other;
}

DisplayView resolveDisplayView(const ColorConfig& config, const DisplayRequest& request, OutputKind kind) {
  DisplayView result;
  if (request.display) {
    requireOneOf(*request.display, config.displays(), "unknown display", "the displays of " + config.name() + " are");
    result.display = request.display->value;
  } else {
    result.display = defaultDisplay(config, kind);
  }

  if (request.view) {
    requireOneOf(*request.view, config.views(result.display), "display '" + result.display + "' has no view",
                 "its views are");
    result.view = request.view->value;
  } else {
    result.view = config.defaultView(result.display);
  }

  if (request.look) {
    requireOneOf(*request.look, config.looks(), "unknown look", "the looks of " + config.name() + " are");
    result.look = request.look->value;
  }
  result.colorSpace = config.displayColorSpace(result.display, result.view);
  result.encoding = displayEncodingOf(result.colorSpace);
  return result;
}

}  // namespace fracaleido::color
