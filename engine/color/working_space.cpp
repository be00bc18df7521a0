// Recognising the working space, so that EXR chromaticities name it correctly and the timeline's
// Rec.709 colours are converted into it. OCIO 2.1 cannot say which primaries a colour space has,
// but every ACES-style config relates its spaces to ACES2065-1 through the aces_interchange role:
// comparing the config's working space -> ACES2065-1 conversion with known conversions built from
// OCIO's own built-in transforms identifies the space without trusting its name.
#include <cmath>
#include <initializer_list>

#include "color/config_impl.h"

namespace fracaleido::color {
namespace {

using Rgb = std::array<float, 3>;

struct KnownSpace {
  const char* what;
  Chromaticities chromaticities;
  std::initializer_list<const char*> toAces2065;  // built-in transform styles, applied in order;
                                                  // a leading '-' applies one inverted
};

// Published chromaticities: IEC 61966-2-1 (Rec.709, D65), SMPTE ST 2065-1 (AP0) and
// S-2014-004 (AP1), both with the ACES white.
const KnownSpace kKnownSpaces[] = {
    {"linear Rec.709",
     {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f},
     {"-UTILITY - ACES-AP1_to_LINEAR-REC709_BFD", "ACEScg_to_ACES2065-1"}},
    {"ACEScg", {0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f}, {"ACEScg_to_ACES2065-1"}},
    {"ACES2065-1", {0.7347f, 0.2653f, 0.0f, 1.0f, 0.0001f, -0.0770f, 0.32168f, 0.33767f}, {"IDENTITY"}},
};

// Colours that tell 3x3 matrices apart: the primaries, a grey and an out-of-gamut value.
constexpr Rgb kProbes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.18f, 0.5f, 0.9f}, {2.0f, 0.01f, 0.3f}};

OCIO::ConstCPUProcessorRcPtr builtinChain(std::initializer_list<const char*> styles) {
  OCIO::GroupTransformRcPtr group = OCIO::GroupTransform::Create();
  for (const char* style : styles) {
    OCIO::BuiltinTransformRcPtr step = OCIO::BuiltinTransform::Create();
    const bool inverse = style[0] == '-';
    step->setStyle(inverse ? style + 1 : style);
    step->setDirection(inverse ? OCIO::TRANSFORM_DIR_INVERSE : OCIO::TRANSFORM_DIR_FORWARD);
    group->appendTransform(step);
  }
  return OCIO::Config::CreateRaw()->getProcessor(group)->getDefaultCPUProcessor();
}

Rgb applied(const OCIO::ConstCPUProcessorRcPtr& processor, Rgb rgb) {
  processor->applyRGB(rgb.data());
  return rgb;
}

bool sameConversion(const OCIO::ConstCPUProcessorRcPtr& a, const OCIO::ConstCPUProcessorRcPtr& b) {
  for (const Rgb& probe : kProbes) {
    const Rgb x = applied(a, probe), y = applied(b, probe);
    for (size_t c = 0; c < 3; ++c)
      if (!(std::abs(x[c] - y[c]) <= 1e-4f * std::max(1.0f, std::abs(y[c])))) return false;
  }
  return true;
}

}  // namespace

WorkingSpace describeWorkingSpace(const OCIO::ConstConfigRcPtr& config) {
  WorkingSpace working;
  working.name = config->getColorSpace(OCIO::ROLE_SCENE_LINEAR)->getName();
  if (!config->hasRole(OCIO::ROLE_INTERCHANGE_SCENE)) return working;

  const OCIO::ConstCPUProcessorRcPtr toAces =
      config->getProcessor(OCIO::ROLE_SCENE_LINEAR, OCIO::ROLE_INTERCHANGE_SCENE)->getDefaultCPUProcessor();
  const KnownSpace& rec709 = kKnownSpaces[0];
  for (const KnownSpace& known : kKnownSpaces) {
    if (!sameConversion(toAces, builtinChain(known.toAces2065))) continue;
    working.chromaticities = known.chromaticities;
    if (&known == &rec709) return working;  // exactly the identity, not a round trip's 1e-7
    break;
  }

  // Linear Rec.709 -> ACES2065-1 (known) -> working space (the config's own conversion).
  const OCIO::ConstCPUProcessorRcPtr fromRec709 = builtinChain(rec709.toAces2065);
  const OCIO::ConstCPUProcessorRcPtr fromAces =
      config->getProcessor(OCIO::ROLE_INTERCHANGE_SCENE, OCIO::ROLE_SCENE_LINEAR)->getDefaultCPUProcessor();
  for (int column = 0; column < 3; ++column) {
    Rgb unit{0, 0, 0};
    unit[size_t(column)] = 1;
    const Rgb converted = applied(fromAces, applied(fromRec709, unit));
    for (int row = 0; row < 3; ++row) working.fromLinearRec709[column][row] = converted[size_t(row)];
  }
  return working;
}

}  // namespace fracaleido::color
