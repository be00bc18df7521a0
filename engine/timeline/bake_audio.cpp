#include "timeline/bake_audio.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "audio/audio_file.h"
#include "core/version.h"
#include "timeline/override_tree.h"
#include "timeline/text.h"
#include "timeline/timeline.h"
#include "timeline/yaml_reader.h"

namespace fracaleido::timeline {
namespace {

// The node at a value path in the (overridden) document; the path was read from it, so it is there.
YAML::Node nodeAt(YAML::Node root, const std::string& path) {
  const std::optional<std::vector<detail::PathStep>> steps = detail::parsePath(path);
  if (!steps) throw InternalError("bake-audio: cannot follow the value path '" + path + "'");
  YAML::Node node = root;
  for (const detail::PathStep& step : *steps) {
    if (step.index)
      node.reset(node[*step.index]);
    else
      node.reset(node[step.key]);
  }
  return node;
}

YAML::Node valueNode(const glm::dvec3& v, TrackValue kind) {
  const bool number = kind == TrackValue::Number || kind == TrackValue::Integer || kind == TrackValue::FovDegrees;
  if (number) return YAML::Node(detail::formatNumber(v.x));
  YAML::Node vector(YAML::NodeType::Sequence);
  for (int c = 0; c < 3; ++c) vector.push_back(detail::formatNumber(v[c]));
  vector.SetStyle(YAML::EmitterStyle::Flow);
  return vector;
}

// A linear track through the value at every frame; keys in flow style, one per line.
YAML::Node bakedTrack(const DrivenValue& driven, const Timeline& timeline, int frames) {
  YAML::Node track(YAML::NodeType::Map);
  track["interpolation"] = "linear";
  YAML::Node keys(YAML::NodeType::Sequence);
  for (int f = 0; f < frames; ++f) {
    YAML::Node key(YAML::NodeType::Map);
    key["frame"] = f;
    key["value"] = valueNode(driven.at(frameTime(timeline, f)), driven.drive->value());
    key.SetStyle(YAML::EmitterStyle::Flow);
    keys.push_back(key);
  }
  track["keys"] = keys;
  track.SetStyle(YAML::EmitterStyle::Block);
  return track;
}

// The baked text must read back and give the driven timeline's values at every frame. A value
// the keys cannot hold (a direction driven to its opposite from one frame to the next, which a
// track refuses) is refused here, at the drive, before anything is written.
void checkBaked(const Timeline& driven, const std::string& text, const std::filesystem::path& output) {
  Timeline baked;
  try {
    baked = parseTimeline(text, output.string());
  } catch (const InputError& e) {
    const auto d = std::find_if(driven.driven.begin(), driven.driven.end(),
                                [&](const DrivenValue& v) { return e.key().rfind(v.path, 0) == 0; });
    if (d == driven.driven.end())
      throw InternalError(std::string("bake-audio: the baked timeline does not read: ") + e.what());
    throw InputError(d->drive->loc(), d->path, "cannot be baked into keys: " + e.message());
  }
  for (int f = 0; f < frameCount(driven); ++f) {
    const double t = frameTime(driven, f);
    if (evaluatedJson(baked, t) != evaluatedJson(driven, t))
      throw InternalError("bake-audio: the baked timeline differs from the driven one at frame " + std::to_string(f));
  }
}

}  // namespace

BakedTimeline bakeAudio(const std::filesystem::path& path, std::span<const Override> overrides,
                        const std::filesystem::path& output) {
  const Timeline timeline = loadTimelineFile(path, overrides);
  const FileLoc top{path.string(), 1, 1};
  if (!timeline.audio) throw InputError(top, "audio", "nothing to bake: the timeline has no audio: {file: ...}");
  if (timeline.driven.empty())
    throw InputError(top, "audio", "nothing to bake: no value has an audio drive (`audio:` beside a value)");
  if (!timeline.audio->available)
    throw InputError(timeline.audio->file.loc, "audio.file",
                     timeline.audio->file.value + " is not here, and baking reads it");
  validateTimeline(timeline);

  detail::ReadContext context;
  YAML::Node root = detail::loadDocument(detail::readTextFile(path), path.string());
  if (!overrides.empty()) root = detail::applyOverrides(root, top, overrides, context);

  BakedTimeline baked;
  baked.frames = frameCount(timeline);
  for (const DrivenValue& driven : timeline.driven) {
    YAML::Node node = nodeAt(root, driven.path);
    node = bakedTrack(driven, timeline, baked.frames);
    // The keys are where the camera is at each frame: re-timing them by arc length again would
    // move it (and one frame is too few keys for a path).
    if (driven.path == "camera.position" && root["camera"].IsMap()) root["camera"].remove("path");
    ++baked.drives;
  }
  YAML::Node audio = root["audio"];
  std::filesystem::path folder = output.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code error;
  const std::filesystem::path relative = std::filesystem::relative(timeline.audio->path, folder, error);
  audio["file"] = (error || relative.empty() ? std::filesystem::absolute(timeline.audio->path) : relative).string();
  try {
    audio["sha256"] = audio::sha256OfFile(timeline.audio->path);
  } catch (const audio::AudioFileError& e) {
    throw InputError(timeline.audio->file.loc, "audio.file", timeline.audio->file.value + ": " + e.what());
  }

  YAML::Emitter out;
  out << root;
  baked.text = "# Baked by Fracaleido " + std::string(kVersion) + " bake-audio from " + path.string() + ": " +
               std::to_string(baked.drives) + " audio drive" + (baked.drives == 1 ? "" : "s") +
               " as keys at every frame.\n# The audio file is needed only for a video's sound; its SHA-256 is checked "
               "when it is there.\n" +
               out.c_str() + "\n";
  checkBaked(timeline, baked.text, output);
  return baked;
}

}  // namespace fracaleido::timeline
