#include "core/aovs.h"

namespace fracaleido {

std::string_view precisionName(AovPrecision precision) {
  switch (precision) {
    case AovPrecision::Half:
      return "half";
    case AovPrecision::Float:
      return "float";
  }
  return "";
}

std::string aovTableMarkdown() {
  std::string table =
      "| Channel | Type | Meaning | Computed by | With samples > 1 |\n"
      "|---|---|---|---|---|\n"
      "| `R G B` | half | scene-linear colour premultiplied by A, no background | shade | average |\n"
      "| `A` | half | coverage (× fog transmittance) | shade | average |\n";
  for (const Aov& row : kAovs) {
    std::string channels;
    for (int c = 0; c < row.components(); ++c)
      channels += (c > 0 ? " " : "") + std::string(row.channels[static_cast<size_t>(c)]);
    table += "| `" + channels + "` | " + std::string(precisionName(row.precision)) + " | " + std::string(row.meaning) +
             " | " + std::string(row.pass) + " | " +
             (row.samples == AovSamples::Average ? "average" : "front-most hit") + " |\n";
  }
  return table;
}

}  // namespace fracaleido
