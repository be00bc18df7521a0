#pragma once
// manifest.csv and manifest.json of a sweep (docs/sweeps.md): one row per variant, all of
// them whichever shard writes it, so every shard writes the same bytes. CSV: a header
// `index,file,<param>,...`, vectors as `x y z` in one cell. JSON: the sweep, its timeline and
// mode, the params in order and per variant {"index", "file", "values": {param: number or
// array}}. Numbers are the shortest text that reads back as the single-precision value the
// variant's timeline holds.
#include <filesystem>
#include <string>
#include <vector>

#include "timeline/sweep_file.h"
#include "timeline/sweep_variants.h"

namespace fracaleido::job {

struct SweepManifest {
  const timeline::SweepFile* sweep = nullptr;
  const std::vector<timeline::SweepVariant>* variants = nullptr;
  std::vector<std::string> files;  // per variant, relative to the output folder
};

std::string manifestCsv(const SweepManifest& manifest);
std::string manifestJson(const SweepManifest& manifest);

// Both files into `folder`, each atomically. Failure on I/O errors.
void writeManifest(const std::filesystem::path& folder, const SweepManifest& manifest);

}  // namespace fracaleido::job
