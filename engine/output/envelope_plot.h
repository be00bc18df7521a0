#pragma once
// `fracaleido audio`'s picture: the audio's waveform and each drive's signal against time, with
// the frame grid, so that a user sees which frame a beat lands on (docs/audio.md). Plain data
// in, a PNG (or TIFF, JPEG) out; OpenImageIO draws the lines and the text.
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace fracaleido::output {

struct PlotLane {
  std::string label;               // "fractal.scale: band 60-250 Hz, gain 0.3"
  std::vector<float> values;       // the signal (0..1) at each plotted frame
  std::vector<double> eventTimes;  // onsets or beats in timeline seconds, marked on the lane
};

struct EnvelopePlot {
  std::string title;
  double fps = 30;
  int firstFrame = 0;  // frames firstFrame .. firstFrame + values.size() - 1
  // The audio's lowest and highest sample between two timeline times (silence: {0, 0}).
  std::function<std::pair<float, float>(double fromSeconds, double toSeconds)> waveform;
  std::vector<PlotLane> lanes;
  int width = 1200;  // pixels
};

// Writes the plot atomically (writeDisplayImage). `font`: a TrueType file for the labels.
// Failure when the text cannot be drawn or the file written.
void writeEnvelopePlot(const std::filesystem::path& path, const EnvelopePlot& plot, const std::filesystem::path& font);

}  // namespace fracaleido::output
