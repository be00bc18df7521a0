#pragma once
// The colour side of a job, settled once before anything is rendered: which OCIO config
// (the precedence of docs/color.md), its working space, and the display, view and look that
// display-referred outputs go through. Every bad name is bad input (exit 2) found here.
// The job ties engine/color to engine/output: output gets a callback and names, never OCIO.
// docs/color.md.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "color/config.h"
#include "color/display_processor.h"
#include "core/frame_buffers.h"
#include "output/display_frame.h"
#include "output/image_writer.h"

namespace fracaleido::timeline {
struct Timeline;
}

namespace fracaleido::job {

// The colour flags as given on the command line; nullopt = not given.
struct ColorRequest {
  std::optional<std::string> ocio;     // --ocio FILE (or `builtin`)
  std::optional<std::string> display;  // --display NAME
  std::optional<std::string> view;     // --view NAME
  std::optional<std::string> look;     // --look NAME
};

using color::OutputKind;

class ColorSetup {
 public:
  // For rendering `timeline` (nullptr: no timeline, as for `encode` and `colors`). A flag beats
  // the timeline's color_management key, which counts only when written (an unwritten key's
  // default must not hide $OCIO or a studio config's own defaults); then $OCIO (config only);
  // then the built-in config. A relative color_management.config is relative to the timeline's
  // folder. `inputSpace` is the colour space of the pixels handed to displayTransform (nullopt:
  // the working space); one the config does not have is reported at its origin.
  ColorSetup(const ColorRequest& request, const timeline::Timeline* timeline, OutputKind kind,
             const std::optional<color::NamedSetting>& inputSpace = std::nullopt);

  const color::ColorConfig& config() const { return config_; }
  const color::DisplayView& displayView() const { return processor_.displayView(); }

  // The renderer shades in linear Rec.709 (a timeline's colours are Rec.709); a studio config's
  // working space may differ, so its pixels (colour, the AOVs that are colours: Aov::color in
  // core/aovs.h, the background plane) are converted once after rendering. No-ops for a
  // Rec.709 working space.
  void toWorkingSpace(FrameBuffers& frame) const;
  glm::vec3 toWorkingSpace(glm::vec3 linearRec709) const;

  // The display transform of one frame (exposure is animatable), for output's display formats.
  output::DisplayTransform displayTransform(float exposureStops) const;
  // What an EXR's numbers are: the working space's name and chromaticities.
  output::SceneColorSpace sceneColorSpace() const;

 private:
  color::ColorConfig config_;
  color::DisplayProcessor processor_;
  bool convertsFromRec709_ = false;
};

// What an image of a frame is written with: the display transform at the frame's exposure,
// the background in the working space, the EXR's colour space, and the provenance metadata.
// One place for `still` and the image-sequence sink.
output::ImageWriteSettings imageWriteSettings(const ColorSetup& colors, glm::vec3 backgroundLinearRec709,
                                              float exposureStops, int displayBits, output::ImageMetadata metadata);

// How display-referred pixels of a colour space (a file's fracaleido:colorSpace) are encoded.
output::DisplayEncoding displayEncodingOf(const std::string& colorSpace);

// `fracaleido colors`: the config's working space, colour spaces, displays with their views,
// and looks, as lines of text. Config choice as above (no timeline).
std::vector<std::string> describeColors(const ColorRequest& request);

// Writes the built-in config's text to `file` (`fracaleido colors --write-config FILE`), for
// ocioconvert and friends or as the start of a studio config. UsageError("--write-config", ...)
// for a missing folder; Failure for I/O errors.
void writeBuiltinColorConfig(const std::filesystem::path& file);

}  // namespace fracaleido::job
