#pragma once
// An audio drive: `scale: {value: 2, audio: {band: [60, 250], gain: 0.3}}` adds gain times a
// signal from the timeline's audio to a value (or to a track's value) at every time
// (docs/audio.md). The signal is 0..1: a band's attack/release envelope, or a pulse that jumps
// to 1 on each onset or beat and decays with `release`. No YAML here (audio_drive_reader.cpp
// reads one).
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "audio/analysis.h"
#include "core/errors.h"
#include "timeline/track.h"

namespace fracaleido::timeline {

enum class AudioSource { Band, Onset, Beat };

struct AudioDriveSettings {
  AudioSource source = AudioSource::Band;
  double lowHz = 0, highHz = 0;  // band, onset: the band
  int everyBeat = 1;             // beat: every n-th beat, from the first
  glm::dvec3 gain{1};            // per component (a number's gain in x)
  double attackSeconds = 0.01;   // band: rise time constant
  double releaseSeconds = 0.25;  // band: fall time constant; pulses: their decay
  double threshold = 0.3;        // onset: how far the flux peak must stand above its surroundings
  double offsetSeconds = 0;      // the timeline's audio.offset: audio time = t - offset
};

class AudioDrive {
 public:
  // `envelope`: the band's followed amplitude (band); `events`: onset or beat times (pulses),
  // in the audio's time. `value`, `rule`, `path` and `loc` are the driven value's, for its
  // checks and messages.
  AudioDrive(AudioDriveSettings settings, std::shared_ptr<const audio::Series> envelope,
             std::shared_ptr<const std::vector<double>> events, TrackValue value, ValueRule rule, std::string path,
             FileLoc loc);

  // The signal at timeline time t, 0..1.
  double signal(double timelineSeconds) const;
  // value + gain * signal(t): integers rounded, directions normalised. Throws InputError at the
  // drive when the sum breaks the value's rule (a colour above 1, a zero scale, fov past 180).
  glm::dvec3 apply(const glm::dvec3& value, double timelineSeconds) const;

  const AudioDriveSettings& settings() const { return settings_; }
  const std::string& path() const { return path_; }
  const FileLoc& loc() const { return loc_; }
  TrackValue value() const { return value_; }
  // Onset or beat times in the audio's time (empty for a band).
  const std::vector<double>& events() const;

 private:
  AudioDriveSettings settings_;
  std::shared_ptr<const audio::Series> envelope_;
  std::shared_ptr<const std::vector<double>> events_;
  TrackValue value_;
  ValueRule rule_;
  std::string path_;
  FileLoc loc_;
};

}  // namespace fracaleido::timeline
