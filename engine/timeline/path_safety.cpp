// Path safety: does the camera fly into the fractal? The CPU distance estimator (the oracle the
// GPU is tested against) gives the camera's clearance; it is compared with the pixel cone's
// width at the distance the camera looks at (|look_at - position| * pixel_angle / detail), the
// scale the shot is framed at. Closer than one cone width, the renderer calls the camera's own
// position a surface at that scale: the camera has entered the fractal. Closer than a few, a
// surface fills the view, magnified far beyond the rest of the shot. (Mandelbulber's rule of
// thumb, "one keyframe does not reduce the distance to the object more than five times",
// turned into a check.)
//
// Frames alone would miss a thin wall the camera crosses between two of them, so the path is
// sphere-traced in time: between two samples A and B the camera keeps a margin m from the
// surface when |B - A| <= clearance(A) + clearance(B) - 2m (the distance estimate is a lower
// bound, so the two balls shrunk by m cover the way, if it runs straight between them);
// otherwise the interval is halved, a few times at most.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <glm/geometric.hpp>

#include "fractal/distance_estimator.h"
#include "scene/camera.h"
#include "timeline/text.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

using detail::formatNumber;

// "A few pixels": a cone this many pixels wide around the view of the look_at point.
constexpr double kClosePixels = 4;

// Halvings of a frame interval at most: 1/256 of a frame, far below anything that shows.
constexpr int kMaxHalvings = 8;

struct Sample {
  int frame = 0;  // the frame showing `time`
  double time = 0;
  glm::dvec3 position{0};
  double clearance = 0;  // distance estimate at the camera
  double coneWidth = 0;  // one pixel's cone width at the look_at distance
  double pixels() const { return clearance / coneWidth; }
};

// A stretch of consecutive samples closer than kClosePixels, and its closest sample.
struct Stretch {
  Sample first, last, closest;
};

Sample sampleAt(const Timeline& timeline, double t) {
  const scene::FrameState s = evaluate(timeline, t);
  const fractal::DistanceEstimator de(s.fractal);
  const scene::CameraBasis basis = scene::cameraBasis(s.camera, s.resolution);
  const double cone = scene::coneFactor(basis, s.resolution.y, s.march.detail);
  const double lookDistance = glm::length(glm::dvec3(s.camera.lookAt) - glm::dvec3(s.camera.position));
  return {s.frame, t, glm::dvec3(s.camera.position), de(s.camera.position), lookDistance * cone};
}

// The samples strictly between a and b that the path needs, in time order.
void refine(const Timeline& timeline, const Sample& a, const Sample& b, int halvings, std::vector<Sample>& out) {
  // The balls shrunk by the margin still cover the way: every point on it keeps the margin.
  const double margin = kClosePixels * std::max(a.coneWidth, b.coneWidth);
  if (halvings == 0 || glm::length(b.position - a.position) <= a.clearance + b.clearance - 2 * margin) return;
  const Sample mid = sampleAt(timeline, (a.time + b.time) / 2);
  refine(timeline, a, mid, halvings - 1, out);
  out.push_back(mid);
  refine(timeline, mid, b, halvings - 1, out);
}

// Every frame, and the samples between frames the path needs.
std::vector<Sample> samplePath(const Timeline& timeline) {
  std::vector<Sample> samples;
  const int frames = frameCount(timeline);
  for (int frame = 0; frame < frames; ++frame) {
    const Sample sample = sampleAt(timeline, frameTime(timeline, frame));
    if (!samples.empty()) refine(timeline, samples.back(), sample, kMaxHalvings, samples);
    samples.push_back(sample);
  }
  return samples;
}

// Milliseconds are plenty (samples between frames land on binary fractions of a frame).
std::string timeText(double t) { return formatNumber(std::round(t * 1000) / 1000); }

std::string pixelsText(double pixels) { return formatNumber(static_cast<float>(std::round(pixels * 10) / 10)); }

// Three significant digits: enough to compare, short enough to read.
std::string distanceText(double d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", d);
  return text;
}

Warning warningFor(const Timeline& timeline, const Stretch& s) {
  const Param<glm::vec3>& position = timeline.camera.position;
  const Sample& c = s.closest;
  const std::string frames = s.first.frame == s.last.frame
                                 ? "frame " + std::to_string(s.first.frame)
                                 : "frames " + std::to_string(s.first.frame) + "-" + std::to_string(s.last.frame);
  const std::string when = s.first.time == s.last.time
                               ? "at " + timeText(c.time) + " s (" + frames + "): "
                               : "from " + timeText(s.first.time) + " s to " + timeText(s.last.time) + " s (" + frames +
                                     "), closest at " + timeText(c.time) + " s: ";
  std::string message;
  if (c.pixels() < 1)
    message = "the camera enters the fractal " + when + distanceText(c.clearance) +
              " from the surface, less than one pixel's cone width at the look_at distance (" +
              distanceText(c.coneWidth) + ")";
  else
    message = "the camera comes within " + pixelsText(c.pixels()) + " pixels' cone width of the fractal " + when +
              distanceText(c.clearance) + " from the surface, where " + formatNumber(kClosePixels) +
              " pixels' cone width at the look_at distance is " + distanceText(kClosePixels * c.coneWidth);
  FileLoc loc = position.loc;
  if (position.track) {
    const size_t k = position.track->nearestKey(c.time);
    const TrackKey& key = position.track->keys()[k];
    message +=
        "; the nearest position key is keys[" + std::to_string(k) + "] at " + formatNumber(key.timeSeconds) + " s";
    loc = key.loc;
  }
  return {loc, "camera.position", message};
}

}  // namespace

std::string Warning::text() const {
  const std::string rest = (key.empty() ? "" : key + ": ") + message;
  // About a value from a flag: in the form of a flag's message.
  if (loc.fromFlag()) return "fracaleido: warning: " + loc.flag + ": " + rest;
  const std::string where = loc.toString();
  return (where.empty() ? "" : where + ": ") + "warning: " + rest;
}

std::vector<PathStretch> cameraPathStretches(const Timeline& timeline) {
  std::vector<PathStretch> stretches;
  const auto close = [&](const Stretch& s) {
    stretches.push_back({s.first.frame, s.last.frame, s.first.time, s.last.time, s.closest.time, s.closest.pixels() < 1,
                         warningFor(timeline, s)});
  };
  std::optional<Stretch> open;
  for (const Sample& sample : samplePath(timeline)) {
    if (sample.pixels() < kClosePixels) {
      if (!open) open = Stretch{sample, sample, sample};
      open->last = sample;
      if (sample.pixels() < open->closest.pixels()) open->closest = sample;
      continue;
    }
    if (open) close(*open);
    open.reset();
  }
  if (open) close(*open);
  return stretches;
}

std::vector<Warning> cameraPathWarnings(const Timeline& timeline) {
  std::vector<Warning> warnings;
  for (const PathStretch& s : cameraPathStretches(timeline)) warnings.push_back(s.warning);
  return warnings;
}

}  // namespace fracaleido::timeline
