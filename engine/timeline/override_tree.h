#pragma once
// Applying --set overrides to the YAML document (overrides.cpp). Internal to engine/timeline.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "timeline/overrides.h"
#include "timeline/yaml_reader.h"

namespace fracaleido::timeline::detail {

// One step of a --set path: a map key ("sphere_fold") or an index into a sequence ("[3]").
struct PathStep {
  std::string key;
  std::optional<size_t> index;
};

// name ('[' digits ']')* ('.' name ('[' digits ']')*)*, e.g. fractal.operators[3].sphere_fold.min_radius2;
// nullopt for anything else.
std::optional<std::vector<PathStep>> parsePath(std::string_view path);

// The document (root, located at rootLoc) with each override applied in order, so a later
// one of the same path wins. A missing map key is created; a value that is a keyframe track
// is replaced whole. Every node an override placed, and every map and sequence rebuilt on its
// path, is added to context.placed, so the reader locates them (a value at its flag, a rebuilt
// map at the original's place). The document itself is not changed: with a YAML alias, a value
// shared by two keys changes only under the path named. A root that is not a map is returned
// as it is (the reader says what is wrong with it). InputError at the flag for an index out of
// range, or a key or index into a value that has none; UsageError("--set") for a bad path.
YAML::Node applyOverrides(const YAML::Node& root, const FileLoc& rootLoc, std::span<const Override> overrides,
                          ReadContext& context);

}  // namespace fracaleido::timeline::detail
