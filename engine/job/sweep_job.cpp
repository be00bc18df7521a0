#include "job/sweep_job.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <map>
#include <set>
#include <system_error>

#include "core/errors.h"
#include "core/version.h"
#include "job/camera_metadata.h"
#include "job/frame_plan.h"
#include "job/frame_sink.h"
#include "job/frame_spec.h"
#include "job/frame_states.h"
#include "job/render_session.h"
#include "job/stop_signals.h"
#include "job/sweep_manifest.h"
#include "output/contact_sheet.h"
#include "output/frame_pattern.h"
#include "output/image_writer.h"
#include "timeline/timeline.h"

namespace fracaleido::job {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Every image of a sweep is a PNG (stills, clip frames, the contact sheet): no AOVs.
constexpr render::RendererOptions kDisplayOnly{.aovs = false};
using timeline::SweepFile;
using timeline::SweepVariant;

double secondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

int indexDigits(int variantCount) {
  return std::max(4, static_cast<int>(std::to_string(std::max(0, variantCount - 1)).size()));
}

// Where a sweep's images go: one pattern over the variants for stills (variant_####.png, the
// "frame" being the variant's index), one pattern per variant for clips.
struct VariantFiles {
  fs::path folder;
  int variantCount = 0;
  bool clips = false;

  output::FramePattern stills() const {
    return output::FramePattern::parse(
        (folder / ("variant_" + std::string(static_cast<size_t>(indexDigits(variantCount)), '#') + ".png")).string());
  }
  output::FramePattern clip(int index) const {
    return output::FramePattern::parse((folder / variantName(index, variantCount) / "f_####.png").string());
  }
  // The image a contact sheet shows: the still, or a clip's first frame.
  fs::path shown(int index, int firstFrame) const {
    return clips ? clip(index).pathFor(firstFrame) : stills().pathFor(index);
  }
};

// The overrides that make variant `v`: the command line's --set first, then one per axis.
std::vector<timeline::Override> overridesOf(const SweepFile& sweep, const SweepVariant& v,
                                            const std::vector<timeline::Override>& common) {
  std::vector<timeline::Override> overrides = common;
  for (size_t a = 0; a < sweep.axes.size(); ++a)
    overrides.push_back({sweep.axes[a].param, timeline::sweepValueYaml(v.values[a]), {}});
  return overrides;
}

std::string describeVariant(const SweepFile& sweep, const SweepVariant& v) {
  std::string text;
  for (size_t a = 0; a < sweep.axes.size(); ++a)
    text += (a ? ", " : "") + sweep.axes[a].param + " = " + timeline::sweepValueYaml(v.values[a]);
  return text;
}

// A problem of one variant's timeline, said at the sweep file: at the axis whose value it is
// (a bad path, a value out of range), else at `timeline:` naming the variant's values (a rule
// between values, such as min_radius2 <= fixed_radius2, broken by the combination).
[[noreturn]] void failVariant(const SweepFile& sweep, const SweepVariant& v, const InputError& e) {
  if (e.loc().fromFlag()) {
    for (size_t a = 0; a < sweep.axes.size(); ++a) {
      const timeline::Override axisOverride{sweep.axes[a].param, timeline::sweepValueYaml(v.values[a]), {}};
      if (e.loc().flag != timeline::flagText(axisOverride)) continue;
      const std::string key = e.key() == axisOverride.path || e.key().empty() ? "" : e.key() + ": ";
      throw InputError(sweep.axes[a].loc, sweep.axes[a].key,
                       "variant " + std::to_string(v.index) + " sets " + axisOverride.path + " = " +
                           axisOverride.value + ": " + key + e.message());
    }
    throw;  // a --set of the command line: reported at that flag, as by still and render
  }
  throw InputError(sweep.timelineLoc, "timeline",
                   "variant " + std::to_string(v.index) + " (" + describeVariant(sweep, v) + "): " + e.what());
}

timeline::Timeline loadVariant(const SweepFile& sweep, const SweepRequest& request, const SweepVariant& v) {
  timeline::Timeline t;
  try {
    t = timeline::loadTimelineFile(sweep.timeline, overridesOf(sweep, v, request.overrides));
    // Bad values at a time: a still's time, or every frame of a clip.
    if (sweep.frames) {
      const int last = timeline::frameCount(t) - 1;
      if (sweep.frames->last > last)
        throw InputError(sweep.frames->loc, "frame_range",
                         "frame " + std::to_string(sweep.frames->last) + " is past the last frame of the timeline (" +
                             std::to_string(last) + ")");
      for (int f = sweep.frames->first; f <= sweep.frames->last; ++f)
        timeline::evaluateWithSamples(t, timeline::frameTime(t, f));
    } else {
      timeline::evaluateWithSamples(t, sweep.timeSeconds);
    }
  } catch (const InputError& e) {
    if (e.loc().file == sweep.displayPath) throw;
    failVariant(sweep, v, e);
  }
  if (request.resolution)
    t.output.resolution.value = *request.resolution;
  else if (sweep.resolution)
    t.output.resolution.value = *sweep.resolution;
  if (sweep.samples) {
    t.render.samples.value = *sweep.samples;
    t.render.samples.track.reset();
    t.render.samples.drive.reset();
  }
  return t;
}

// The timeline as the sweep names it, with the command line's --set: its own errors are
// reported as they are; a file that is not there, at the sweep's `timeline:` key.
timeline::Timeline loadBase(const SweepFile& sweep, const SweepRequest& request) {
  try {
    return timeline::loadTimelineFile(sweep.timeline, request.overrides);
  } catch (const InputError& e) {
    if (e.loc().file == sweep.timeline.string() && !e.loc().known() && !e.loc().fromFlag())
      throw InputError(sweep.timelineLoc, "timeline", "'" + sweep.timeline.string() + "': " + e.message());
    throw;
  }
}

void checkOutputFolder(const fs::path& folder) {
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec)) throw UsageError("-o", "'" + folder.string() + "' is not a folder");
    return;
  }
  const fs::path parent = folder.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw UsageError("-o", "the folder '" + parent.string() + "' does not exist");
}

std::optional<fs::path> chooseFont(const SweepRequest& request, const SweepCallbacks& callbacks) {
  std::error_code ec;
  if (request.font) {
    if (!fs::is_regular_file(*request.font, ec))
      throw UsageError("--font", "cannot read the font file '" + request.font->string() + "'");
    return request.font;
  }
  if (fs::is_regular_file(output::kDefaultContactSheetFont, ec)) return fs::path(output::kDefaultContactSheetFont);
  if (callbacks.warning)
    callbacks.warning(std::string("fracaleido: warning: --font: ") + output::kDefaultContactSheetFont +
                      " is not installed (Debian: fonts-dejavu-core); the contact sheet will have no labels");
  return std::nullopt;
}

// A contact sheet label names a value by its last path component ("min_radius2"), or by its
// whole path where two axes end alike.
std::vector<std::string> shortNames(const SweepFile& sweep) {
  std::vector<std::string> names;
  for (const timeline::SweepAxis& axis : sweep.axes) {
    const size_t dot = axis.param.rfind('.');
    names.push_back(dot == std::string::npos ? axis.param : axis.param.substr(dot + 1));
  }
  for (size_t a = 0; a < names.size(); ++a)
    if (std::count(names.begin(), names.end(), names[a]) > 1) names[a] = sweep.axes[a].param;
  return names;
}

std::vector<std::string> labelOf(const SweepVariant& v, const std::vector<std::string>& names) {
  std::vector<std::string> lines;
  for (size_t a = 0; a < names.size(); ++a)
    lines.push_back((a == 0 ? "#" + std::to_string(v.index) + "  " : std::string()) + names[a] + " = " +
                    timeline::sweepValueYaml(v.values[a]));
  return lines;
}

// Per variant of this run: the frames it still needs (a still: {0}), after what is there.
struct Work {
  int index = 0;
  std::vector<int> frames;
};

std::vector<int> wantedFrames(const SweepFile& sweep) {
  std::vector<int> frames;
  if (!sweep.frames) return {0};
  for (int f = sweep.frames->first; f <= sweep.frames->last; ++f) frames.push_back(f);
  return frames;
}

// Which of a variant's frames exist (a still: {0} when its file does).
std::vector<int> presentFrames(const VariantFiles& files, const SweepFile& sweep, int index,
                               const std::set<int>& stillsThere) {
  if (!sweep.frames) return stillsThere.count(index) ? std::vector<int>{0} : std::vector<int>{};
  std::vector<int> there;
  for (const int f : files.clip(index).existingFrames())
    if (f >= sweep.frames->first && f <= sweep.frames->last) there.push_back(f);
  return there;
}

std::set<int> stillsThere(const VariantFiles& files) {
  if (files.clips) return {};
  const std::vector<int> there = files.stills().existingFrames();
  return {there.begin(), there.end()};
}

std::vector<Work> plan(const SweepFile& sweep, const VariantFiles& files, const std::vector<int>& shard,
                       const SweepRequest& request, SweepPlan& result) {
  const std::vector<int> wanted = wantedFrames(sweep);
  const std::set<int> stills = stillsThere(files);
  std::vector<Work> work;
  std::vector<int> present;
  for (const int index : shard) {
    const std::vector<int> there = presentFrames(files, sweep, index, stills);
    if (!there.empty()) present.push_back(index);
    Work w{index, wanted};
    if (request.existing == ExistingFrames::Resume) w.frames = framesMissing(wanted, there);
    if (w.frames.empty())
      ++result.skipped;
    else
      work.push_back(std::move(w));
  }
  if (!present.empty() && request.existing == ExistingFrames::Refuse)
    refuseExisting(files.folder, std::to_string(present.size()) + " of this sweep's variants", present, "ones");
  return work;
}

// A clip's leftovers are its frames'; a still's is the stills pattern's "frame" of its index.
int removeLeftovers(const VariantFiles& files, const std::vector<Work>& work) {
  if (files.clips) {
    int removed = 0;
    for (const Work& w : work) removed += job::removeLeftovers(files.clip(w.index), w.frames);
    return removed;
  }
  std::vector<int> indices;
  for (const Work& w : work) indices.push_back(w.index);
  return job::removeLeftovers(files.stills(), indices);
}

// Every variant of the sweep complete in the folder (this shard's and the others').
int missingVariants(const SweepFile& sweep, const VariantFiles& files) {
  const std::vector<int> wanted = wantedFrames(sweep);
  const std::set<int> stills = stillsThere(files);
  int missing = 0;
  for (int i = 0; i < files.variantCount; ++i)
    if (presentFrames(files, sweep, i, stills).size() != wanted.size()) ++missing;
  return missing;
}

}  // namespace

SweepShard parseShard(const std::string& text) {
  const size_t slash = text.find('/');
  SweepShard shard{-1, 0};
  const auto number = [](std::string_view part, int& value) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return !part.empty() && ec == std::errc() && end == part.data() + part.size();
  };
  if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), shard.index) ||
      !number(std::string_view(text).substr(slash + 1), shard.count))
    throw UsageError("--shard", "expected I/N such as 0/4 (shard I of N, 0-based), got '" + text + "'");
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
    throw UsageError("--shard", "I must be between 0 and N-1 in I/N, got '" + text + "'");
  return shard;
}

std::string variantName(int index, int variantCount) {
  std::string digits = std::to_string(index);
  digits.insert(0, static_cast<size_t>(std::max(0, indexDigits(variantCount) - static_cast<int>(digits.size()))), '0');
  return "variant_" + digits;
}

SweepResult runSweep(const SweepRequest& request, const SweepCallbacks& callbacks) {
  const Clock::time_point start = Clock::now();
  // Bad input first, all of it, before a device is touched or a file is written.
  const SweepFile sweep = timeline::loadSweepFile(request.sweepFile);
  const std::vector<SweepVariant> variants = timeline::sweepVariants(sweep);
  const int count = static_cast<int>(variants.size());
  const SweepShard shard = request.shard.value_or(SweepShard{});
  checkOutputFolder(request.outputFolder);
  const timeline::Timeline base = loadBase(sweep, request);
  const ColorSetup colors(request.color, &base, OutputKind::Image);
  std::vector<int> shardVariants;
  std::map<int, timeline::Timeline> timelines;  // this shard's variants
  for (const SweepVariant& v : variants) {
    timeline::Timeline t = loadVariant(sweep, request, v);  // every variant: all shards refuse alike
    if (v.index % shard.count != shard.index) continue;
    shardVariants.push_back(v.index);
    timelines.emplace(v.index, std::move(t));
  }
  if (callbacks.warning)
    for (const timeline::Warning& w : base.warnings) callbacks.warning(w.text());
  // As render warns about a sequence (a still has no path to fly).
  if (callbacks.warning && sweep.frames)
    for (const timeline::Warning& w : timeline::cameraPathWarnings(base)) callbacks.warning(w.text());
  const std::optional<fs::path> font = chooseFont(request, callbacks);
  const VariantFiles files{request.outputFolder, count, sweep.frames.has_value()};

  SweepResult result;
  result.plan.variants = count;
  result.plan.framesPerVariant = static_cast<int>(wantedFrames(sweep).size());
  result.plan.resolution =
      timelines.empty() ? base.output.resolution.value : timelines.begin()->second.output.resolution.value;
  const std::vector<Work> work = plan(sweep, files, shardVariants, request, result.plan);
  for (const Work& w : work) result.plan.toRender.push_back(w.index);

  // Checks done: from here on the folder is written.
  std::error_code ec;
  fs::create_directory(request.outputFolder, ec);
  if (ec) throw Failure("cannot create the folder '" + request.outputFolder.string() + "': " + ec.message());
  if (request.existing != ExistingFrames::Refuse) result.plan.removedTemporaries = removeLeftovers(files, work);
  SweepManifest manifest{&sweep, &variants, {}};
  for (int i = 0; i < count; ++i)
    manifest.files.push_back(variantName(i, count) + (files.clips ? "/f_####.png" : ".png"));
  writeManifest(request.outputFolder, manifest);
  if (callbacks.started) callbacks.started(result.plan);

  if (!work.empty()) {
    const StopSignals stopSignals;
    render::RendererOptions options = kDisplayOnly;
    options.plannedFrames = static_cast<int>(work.size());  // at most: a renderer may serve fewer
    // Usually one renderer serves the whole sweep: variants seldom change the operator stack
    // or the resolution.
    RenderSession session(request.device, options);
    const Clock::time_point renderingBegan = Clock::now();
    Clock::time_point previous = renderingBegan;
    for (const Work& w : work) {
      const timeline::Timeline& t = timelines.at(w.index);
      // The still's frame (with its samples' states, for a still under a shutter), and what a new
      // renderer warms up for (a clip's colouring and AO mode are the same at every time).
      const FrameStates stillStates =
          files.clips ? FrameStates{timeline::evaluate(t, sweep.timeSeconds), {}} : evaluateFrame(t, sweep.timeSeconds);
      const scene::FrameState& still = stillStates.frame;
      render::FrameRenderer* renderer = &session.rendererFor(t, request.resolution.has_value(), still);
      result.renderers = session.renderersMade();
      if (files.clips) {
        const output::FramePattern pattern = files.clip(w.index);
        fs::create_directory(pattern.folder(), ec);
        if (ec) throw Failure("cannot create the folder '" + pattern.folder().string() + "': " + ec.message());
        ImageSequenceSink sink(
            pattern, colors,
            ImageSequenceSink::Settings{0, kVersion, t.contentHash, t.displayPath, t.output.fps.value});
        for (const int f : w.frames) {
          if ((result.stoppedBySignal = StopSignals::received()) != 0) break;
          const double seconds = timeline::frameTime(t, f);
          const FrameStates states = evaluateFrame(t, seconds);
          const scene::FrameState& state = states.frame;
          sink.consume({f, seconds, state.background, state.exposure, 0, cameraMetadata(state)},
                       renderer->render(state, states.atSamples));
        }
      } else if ((result.stoppedBySignal = StopSignals::received()) == 0) {
        FrameBuffers frame = renderer->render(still, stillStates.atSamples);
        colors.toWorkingSpace(frame);
        output::writeImage(files.stills().pathFor(w.index), frame,
                           imageWriteSettings(colors, still.background, still.exposure, 0,
                                              {kVersion, t.contentHash, t.displayPath, still.frame, sweep.timeSeconds,
                                               0, cameraMetadata(still)}));
      }
      if (result.stoppedBySignal) break;
      ++result.written;
      const Clock::time_point now = Clock::now();
      if (callbacks.variantDone)
        callbacks.variantDone({w.index, result.written, static_cast<int>(work.size()), secondsBetween(previous, now),
                               secondsBetween(renderingBegan, now)});
      previous = now;
    }
    result.validationErrors = session.validationErrors();
  }

  if (!result.stoppedBySignal) {
    result.missing = missingVariants(sweep, files);
    if (result.missing == 0) {
      const std::vector<std::string> names = shortNames(sweep);
      const int firstFrame = sweep.frames ? sweep.frames->first : 0;
      std::vector<output::ContactSheetEntry> entries;
      for (const SweepVariant& v : variants) entries.push_back({files.shown(v.index, firstFrame), labelOf(v, names)});
      const fs::path sheet = request.outputFolder / "contact_sheet.png";
      output::writeContactSheet(
          sheet, entries,
          {font,
           colors.displayTransform(0),
           {kVersion, base.contentHash, sweep.displayPath, firstFrame, sweep.frames ? 0 : sweep.timeSeconds}});
      result.contactSheet = sheet;
    }
  }
  result.totalSeconds = secondsBetween(start, Clock::now());
  return result;
}

}  // namespace fracaleido::job
