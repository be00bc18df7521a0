#pragma once
// Reading `audio:` (the timeline's soundtrack) and the `audio:` drives beside values
// (docs/audio.md). Internal to engine/timeline.
//
//   audio: {file: song.flac, offset: 0s, sha256: ...}     # sha256: written by bake-audio
//   scale: {value: 2, audio: {band: [60, 250], gain: 0.3, attack: 0.01s, release: 0.25s}}
//   angle: {keys: [...], audio: {onset: [2000, 8000], gain: 15, release: 0.2s, threshold: 0.3}}
//   intensity: {value: 1, audio: {beat: 1, gain: 2, release: 0.3s}}
#include <memory>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "timeline/timeline.h"
#include "timeline/yaml_reader.h"

namespace fracaleido::timeline::detail {

// The `audio:` entry of the document, if any: the file resolved against the timeline's folder,
// decoded (cached), its hash checked against `sha256:`. Fills context.audio. A file that cannot
// be used fails at audio.file, unless the timeline is baked (has sha256) and the file is simply
// not there: then `available` is false and only a drive that reads it fails.
std::optional<AudioSettings> readAudioFirst(const YAML::Node& root, const FileLoc& rootLoc,
                                            const std::string& displayPath, ReadContext& context);

// The drive in `field` (the `audio:` map beside a value) for a value of that kind and rule;
// `valuePath` names the value ("fractal.scale"). Needs the timeline's audio.
std::shared_ptr<const AudioDrive> readAudioDrive(const Field& field, TrackValue value, ValueRule rule, int components,
                                                 const std::string& valuePath);

}  // namespace fracaleido::timeline::detail
