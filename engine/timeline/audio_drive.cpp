#include "timeline/audio_drive.h"

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "timeline/text.h"

namespace fracaleido::timeline {

AudioDrive::AudioDrive(AudioDriveSettings settings, std::shared_ptr<const audio::Series> envelope,
                       std::shared_ptr<const std::vector<double>> events, TrackValue value, ValueRule rule,
                       std::string path, FileLoc loc)
    : settings_(settings),
      envelope_(std::move(envelope)),
      events_(std::move(events)),
      value_(value),
      rule_(rule),
      path_(std::move(path)),
      loc_(std::move(loc)) {}

const std::vector<double>& AudioDrive::events() const {
  static const std::vector<double> none;
  return events_ ? *events_ : none;
}

double AudioDrive::signal(double t) const {
  const double audioTime = t - settings_.offsetSeconds;
  if (settings_.source == AudioSource::Band) return audio::sampleAt(*envelope_, audioTime, settings_.releaseSeconds);
  return audio::pulseAt(*events_, audioTime, settings_.releaseSeconds);
}

glm::dvec3 AudioDrive::apply(const glm::dvec3& value, double t) const {
  const bool number = value_ == TrackValue::Number || value_ == TrackValue::Integer || value_ == TrackValue::FovDegrees;
  glm::dvec3 v = value + settings_.gain * signal(t);
  if (number) v.y = v.z = 0;
  if (value_ == TrackValue::Integer) v.x = std::round(v.x);
  const auto shortNumber = [](double x) {  // 4 digits: the envelope's rounding is no news
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", x);
    return std::string(text);
  };
  const auto failHere = [&](const std::string& problem) {
    throw InputError(loc_, path_,
                     "at " + detail::formatSeconds(t) + " the audio drive takes the value to " +
                         (number ? shortNumber(v.x)
                                 : "[" + shortNumber(v.x) + ", " + shortNumber(v.y) + ", " + shortNumber(v.z) + "]") +
                         ", which " + problem + " (lower its gain, or move the value away from the limit)");
  };
  if (value_ == TrackValue::Direction) {
    if (glm::length(v) < 1e-9) failHere("is no direction");
    return glm::normalize(v);
  }
  if (rule_.kind == ValueRule::Kind::NonZeroVector && v == glm::dvec3(0)) failHere("must be a non-zero vector");
  for (int c = 0; c < (number ? 1 : 3); ++c) {
    const std::string problem = rule_.problem(v[c]);
    if (!problem.empty()) failHere(problem);
  }
  return v;
}

}  // namespace fracaleido::timeline
