#include "job/sweep_manifest.h"

#include "core/json_text.h"
#include "output/atomic_file.h"

namespace fracaleido::job {
namespace {

// RFC 4180: a cell with a comma, quote or line break is quoted, its quotes doubled.
std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string manifestCsv(const SweepManifest& manifest) {
  std::string text = "index,file";
  for (const timeline::SweepAxis& axis : manifest.sweep->axes) text += "," + csvCell(axis.param);
  text += "\n";
  for (const timeline::SweepVariant& variant : *manifest.variants) {
    text += std::to_string(variant.index) + "," + csvCell(manifest.files[static_cast<size_t>(variant.index)]);
    for (const timeline::SweepValue& value : variant.values) text += "," + timeline::sweepValueCsv(value);
    text += "\n";
  }
  return text;
}

std::string manifestJson(const SweepManifest& manifest) {
  const timeline::SweepFile& sweep = *manifest.sweep;
  std::string text = "{\n  \"sweep\": " + jsonString(sweep.displayPath) +
                     ",\n  \"timeline\": " + jsonString(sweep.timeline.string()) +
                     ",\n  \"mode\": " + jsonString(std::string(timeline::sweepModeName(sweep.mode))) + ",\n";
  if (sweep.mode == timeline::SweepMode::Random)
    text += "  \"count\": " + std::to_string(sweep.count) + ",\n  \"seed\": " + std::to_string(sweep.seed) + ",\n";
  text += "  \"params\": [";
  for (size_t a = 0; a < sweep.axes.size(); ++a) text += (a ? ", " : "") + jsonString(sweep.axes[a].param);
  text += "],\n  \"variants\": [\n";
  const std::vector<timeline::SweepVariant>& variants = *manifest.variants;
  for (size_t v = 0; v < variants.size(); ++v) {
    text += "    {\"index\": " + std::to_string(variants[v].index) +
            ", \"file\": " + jsonString(manifest.files[static_cast<size_t>(variants[v].index)]) + ", \"values\": {";
    for (size_t a = 0; a < sweep.axes.size(); ++a)
      text +=
          (a ? ", " : "") + jsonString(sweep.axes[a].param) + ": " + timeline::sweepValueJson(variants[v].values[a]);
    text += std::string("}}") + (v + 1 < variants.size() ? "," : "") + "\n";
  }
  return text + "  ]\n}\n";
}

void writeManifest(const std::filesystem::path& folder, const SweepManifest& manifest) {
  output::writeTextFileAtomically(folder / "manifest.csv", manifestCsv(manifest));
  output::writeTextFileAtomically(folder / "manifest.json", manifestJson(manifest));
}

}  // namespace fracaleido::job
