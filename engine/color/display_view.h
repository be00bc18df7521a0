#pragma once
// Which display, view and look a display-referred output goes through: the user's names checked
// against the config (an unknown name is an error with a did-you-mean, before any rendering), and
// the documented defaults (docs/color.md) where nothing was asked for.
#include <optional>
#include <string>

#include "color/config.h"
#include "color/setting.h"

namespace fracaleido::color {

// Images default to an sRGB monitor, video to a Rec.1886 / Rec.709 video display.
enum class OutputKind { Image, Video };

// The user's names; nullopt = not asked for (a flag not given, a timeline key not written).
struct DisplayRequest {
  std::optional<NamedSetting> display;
  std::optional<NamedSetting> view;
  std::optional<NamedSetting> look;
};

// How the display colour space encodes light, for the colour tags of a file (PNG's sRGB or gAMA
// chunk, a video stream's transfer characteristic). Recognised by name ("sRGB", "1886" / "709"),
// which is exact for the built-in config and a good guess for studio configs.
enum class DisplayEncoding { Srgb, Bt1886, Other };
DisplayEncoding displayEncodingOf(const std::string& colorSpace);

struct DisplayView {
  std::string display;
  std::string view;
  std::string look;        // "" = none (the view's own looks, if any, still apply)
  std::string colorSpace;  // what the pair ends in: "sRGB - Display", "raw" for the Raw view
  DisplayEncoding encoding = DisplayEncoding::Other;
};

// Unasked display: for images "sRGB" in the built-in config, else the config's default display;
// for video "Rec.1886" in the built-in config, else the first display whose name mentions 1886 or
// 709, else the default display. Unasked view: the display's default view. Unknown names throw at
// their origin (UsageError for a flag, InputError for a timeline key).
DisplayView resolveDisplayView(const ColorConfig& config, const DisplayRequest& request, OutputKind kind);

}  // namespace fracaleido::color
