#pragma once
// `fracaleido sweep S.yaml -o DIR` (docs/sweeps.md): every variant of a sweep file rendered
// into DIR, with manifest.csv, manifest.json and contact_sheet.png.
//
// Everything that can be refused is refused first (exit 2, nothing written): the sweep file,
// every variant's timeline (its overrides applied and read like the file's own values, each
// still's time or clip's frames evaluated), the flags, and variants already in DIR (unless
// --resume or --overwrite). Then one renderer renders the variants in order (shaders compiled
// once; a new renderer only where a variant's operator stack or resolution differs).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "job/render_job.h"
#include "job/still_job.h"
#include "timeline/overrides.h"
#include "timeline/sweep_file.h"
#include "timeline/sweep_variants.h"

namespace fracaleido::job {

// --shard I/N: this run renders the variants whose index % N == I (0-based), so a Slurm array
// of N tasks passes $SLURM_ARRAY_TASK_ID as I.
struct SweepShard {
  int index = 0;
  int count = 1;
};

// "I/N" -> {I, N}; UsageError("--shard", ...) unless 0 <= I < N.
SweepShard parseShard(const std::string& text);

struct SweepRequest {
  std::filesystem::path sweepFile;
  std::filesystem::path outputFolder;         // created when missing (its parent must exist)
  std::vector<timeline::Override> overrides;  // --set: every variant, before the axes' values
  ExistingFrames existing = ExistingFrames::Refuse;
  std::optional<SweepShard> shard;
  std::optional<glm::ivec2> resolution;  // --resolution beats the sweep's output.resolution
  // --font: the labels' TrueType font; nullopt: output::kDefaultContactSheetFont, or a sheet
  // without labels (and a warning) where that is not installed.
  std::optional<std::filesystem::path> font;
  DeviceChoice device;
  ColorRequest color;
};

// "variant_0003": the stem of a variant's output in the output folder, variant_0003.png for a
// still, variant_0003/f_####.png for a clip. Four digits, more when the sweep has over 10000.
std::string variantName(int index, int variantCount);

struct SweepPlan {
  int variants = 0;           // in the sweep (the manifest lists them all)
  std::vector<int> toRender;  // this run's, in order
  int skipped = 0;            // this shard's variants already complete (--resume)
  int removedTemporaries = 0;
  glm::ivec2 resolution{0, 0};
  int framesPerVariant = 1;  // a clip's frame count; 1 for stills
};

struct VariantProgress {
  int index = 0;              // the variant just written
  int done = 0;               // variants written so far, this one included
  int total = 0;              // variants this run writes
  double variantSeconds = 0;  // since the previous one was written
  double elapsedSeconds = 0;  // since rendering began (device start and shader compile included)
};

struct SweepCallbacks {
  std::function<void(const std::string& warning)> warning;
  std::function<void(const SweepPlan& plan)> started;
  std::function<void(const VariantProgress& progress)> variantDone;
};

struct SweepResult {
  SweepPlan plan;
  int written = 0;
  // The contact sheet, written when every variant of the sweep is in the folder (the last
  // shard to finish writes it); nullopt otherwise, with `missing` variants still to come.
  std::optional<std::filesystem::path> contactSheet;
  int missing = 0;
  int renderers = 0;  // renderers made (1 unless variants change the operator stack or resolution)
  double totalSeconds = 0;
  int validationErrors = 0;
  int stoppedBySignal = 0;  // as RenderResult::stoppedBySignal
};

SweepResult runSweep(const SweepRequest& request, const SweepCallbacks& callbacks = {});

}  // namespace fracaleido::job
