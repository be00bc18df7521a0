#pragma once
// The words a timeline writes for its enumerations, for printing values back (`eval`). They
// are defined in parse.cpp beside the tables the reader uses, so the two cannot drift.
// Internal to engine/timeline.
#include <string_view>

#include "timeline/timeline.h"

namespace fracaleido::timeline::detail {

std::string_view coloringModeName(scene::ColoringMode mode);
std::string_view aoModeName(AoMode mode);

}  // namespace fracaleido::timeline::detail
