#pragma once
// Private to engine/color: what a ColorConfig holds. The only header that includes OCIO.
#include <OpenColorIO/OpenColorIO.h>

#include "color/config.h"

namespace fracaleido::color {

namespace OCIO = OCIO_NAMESPACE;

struct ColorConfig::Impl {
  OCIO::ConstConfigRcPtr config;
  ConfigSource source;
  WorkingSpace workingSpace;
};

// The working space of a loaded config (working_space.cpp).
WorkingSpace describeWorkingSpace(const OCIO::ConstConfigRcPtr& config);

}  // namespace fracaleido::color
