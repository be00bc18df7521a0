#pragma once
// The OpenColorIO config that ships inside Fracaleido (engine/color/fracaleido.ocio, embedded at
// build time): linear Rec.709 as the working space, ACEScg and ACES2065-1, sRGB and Rec.1886
// displays with Standard, ACES 1.0 - SDR Video and Raw views. docs/color.md describes it.
#include <string_view>

namespace fracaleido::color {

// The config's YAML text, exactly as in fracaleido.ocio.
std::string_view builtinConfigText();

}  // namespace fracaleido::color
