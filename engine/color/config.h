#pragma once
// engine/color: OpenColorIO behind a small interface (OCIO's headers stay in this module's .cpp
// files). A ColorConfig is either the config shipped inside Fracaleido or a studio config file;
// it names the working space (the scene_linear role), the displays, views and looks.
// docs/color.md is the user's view of all this.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>

#include "color/setting.h"

namespace fracaleido::color {

// Which config to load, and what chose it.
struct ConfigSource {
  std::optional<std::filesystem::path> file;  // nullopt: the built-in config
  SettingOrigin origin;                       // empty for the built-in fallback

  // "built-in" or "studio.ocio (from --ocio)", for `fracaleido colors` and messages.
  std::string describe() const;
};

// The config precedence (docs/color.md): --ocio, then color_management.config, then $OCIO, then the
// built-in config. `timelineConfig` is passed only when the key is written in the timeline: its
// documented default (`builtin`) stands for "not chosen", so that $OCIO still applies to a
// timeline that says nothing; writing `config: builtin` pins the built-in config even when $OCIO
// is set. The value `builtin` (from a flag or a key) names the built-in config; an empty or
// missing $OCIO counts as unset. Relative paths are taken as given (the job resolves a timeline's
// path against the timeline's folder first).
ConfigSource chooseConfig(const std::optional<NamedSetting>& ocioFlag,
                          const std::optional<NamedSetting>& timelineConfig, const char* ocioEnvironment);

// xy chromaticities of a colour space's primaries and white, as OpenEXR stores them:
// red x, red y, green x, green y, blue x, blue y, white x, white y.
using Chromaticities = std::array<float, 8>;

// What the renderer's numbers mean in a config: the working space and how the timeline's
// colours (sRGB-encoded Rec.709, decoded to linear Rec.709 on load) get into it.
struct WorkingSpace {
  std::string name;  // the scene_linear role's colour space ("lin_rec709" in the built-in config)
  // Known when the working space is linear Rec.709, ACEScg or ACES2065-1, recognised through the
  // config's aces_interchange role; nullopt otherwise (the EXR then carries no chromaticities
  // rather than wrong ones).
  std::optional<Chromaticities> chromaticities;
  // Linear Rec.709 -> working space. The identity for a Rec.709 working space, and also when the
  // config has no aces_interchange role to relate the two (colours are then used as written).
  glm::mat3 fromLinearRec709{1.0f};
};

class ColorConfig {
 public:
  // The config shipped inside Fracaleido (builtin_config.h).
  static ColorConfig builtin();
  // Loads and validates the chosen config. A file that cannot be read or is not a valid OCIO
  // config, or a config without a scene_linear role, is reported at source.origin (exit 2).
  static ColorConfig load(const ConfigSource& source);

  const ConfigSource& source() const;
  bool isBuiltin() const { return !source().file.has_value(); }
  // "the built-in config" or "OCIO config 'studio.ocio'", for messages.
  std::string name() const;

  const WorkingSpace& workingSpace() const;

  // Names in the config's own order. Colour spaces include the display colour spaces.
  std::vector<std::string> colorSpaces() const;
  std::vector<std::string> displays() const;  // the active displays
  std::string defaultDisplay() const;
  std::vector<std::string> views(const std::string& display) const;  // empty for an unknown display
  std::string defaultView(const std::string& display) const;
  std::vector<std::string> looks() const;
  bool hasColorSpace(const std::string& name) const;  // also accepts aliases and role names
  std::string colorSpaceDescription(const std::string& name) const;
  // What a display's view is for: its view transform's description (the colour space's for a
  // view without one, such as Raw); "" when the config says nothing.
  std::string viewDescription(const std::string& display, const std::string& view) const;
  // The colour space a display/view pair ends in: "sRGB - Display", or "raw" for the Raw view.
  std::string displayColorSpace(const std::string& display, const std::string& view) const;

  // The OCIO config itself, for this module's .cpp files (an OCIO::ConstConfigRcPtr).
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  explicit ColorConfig(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;  // OCIO configs are immutable and shared: copies are cheap
};

}  // namespace fracaleido::color
