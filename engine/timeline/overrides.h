#pragma once
// `--set PATH=VALUE`: a value of the timeline given on the command line (or by a sweep) instead
// of in the file. Overrides are applied to the YAML document before it is read, so a value set
// this way passes every check, default and message of the file's own values; an error in it is
// reported against the flag: "fracaleido: error: --set fractal.scale=abc: fractal.scale:
// expected a number, got 'abc'". The rules are docs/timeline-format.md, "Overrides".
#include <string>
#include <string_view>

namespace fracaleido::timeline {

// One --set: the value path as eval prints it ("fractal.scale",
// "fractal.operators[3].sphere_fold.min_radius2", "camera.position", "camera.position[1]") and
// the value as YAML flow text ("2.1", "[1, 0, 0]", "orbit_trap", or a whole track "{keys: [...]}").
struct Override {
  std::string path;
  std::string value;
  std::string flag;  // how messages name it, for a flag that stands for one (--shutter 0.5); empty: --set PATH=VALUE
};

// Parses the argument of --set ("PATH=VALUE", split at the first '='). UsageError naming --set
// on a bad form: no '=', an empty path, a malformed path ("a..b", "ops[x]"). The value is not
// checked here: parseTimeline reads it as YAML and checks it like the file's own.
Override parseOverride(std::string_view argument);

// "--set PATH=VALUE": how messages name the override.
std::string flagText(const Override& override);

}  // namespace fracaleido::timeline
